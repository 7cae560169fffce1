#pragma once
// Reading one XML element of an .osim file: typed access to its property children, each marked as
// read, and a final check that every child was either read or is one musclesim may ignore.
// Internal to the io library.

#include "musclesim/io/OsimReader.h"
#include "musclesim/model/ModelSpec.h"

#include <tinyxml2.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace musclesim::io::detail {

/// What a whole read shares: the file name, and which elements came from a --set.
struct OsimContext {
    std::string source_name;
    std::map<const tinyxml2::XMLElement*, std::string> set_origin; // element -> setting text

    /// "<file>:<line>: " or "--set <setting>: " for `element`.
    std::string where(const tinyxml2::XMLElement* element) const;
    [[noreturn]] void fail(const tinyxml2::XMLElement* element, const std::string& message) const;
};

/// Tags that never affect the dynamics; skipped wherever they appear.
bool isIgnorableTag(const std::string& tag);

/// The last component of an OpenSim path: "/bodyset/humerus" -> "humerus" (a name stays itself).
std::string lastPathComponent(const std::string& path);

/// "Millard2012EquilibriumMuscle 'biceps'" or "<mass>".
std::string describe(const tinyxml2::XMLElement* element);

class ElementReader {
public:
    ElementReader(const tinyxml2::XMLElement* element, const OsimContext& context);

    const tinyxml2::XMLElement* element() const { return m_element; }
    /// The name attribute ("" if absent).
    std::string name() const;
    /// The child with this tag (marked read), or null.
    const tinyxml2::XMLElement* child(const char* tag);
    /// Marks a child as read without looking at it (a property musclesim accepts and ignores).
    void ignore(const char* tag);
    /// Marks one particular child element as read.
    void accept(const tinyxml2::XMLElement* child) { m_read.insert(child); }

    std::optional<double> number(const char* tag);
    double number(const char* tag, double default_value);
    std::optional<bool> flag(const char* tag);
    bool flag(const char* tag, bool default_value);
    std::optional<std::string> text(const char* tag);
    Vec3d vec3(const char* tag, const Vec3d& default_value);
    std::vector<double> numbers(const char* tag, std::size_t count,
                                const std::vector<double>& default_value);
    /// Space-separated numbers, as many as there are (none if the child is absent).
    std::vector<double> numberList(const char* tag);

    /// Throws naming the first child that was neither read nor ignorable.
    void finish() const;

    [[noreturn]] void fail(const tinyxml2::XMLElement* at, const std::string& message) const {
        m_context.fail(at, message);
    }
    const OsimContext& context() const { return m_context; }

private:
    const tinyxml2::XMLElement* m_element;
    const OsimContext& m_context;
    std::set<const tinyxml2::XMLElement*> m_read;
};

/// Children of `<objects>` inside `list` (e.g. a BodySet), or none if it has no objects element.
std::vector<const tinyxml2::XMLElement*> listObjects(ElementReader& list);

} // namespace musclesim::io::detail
