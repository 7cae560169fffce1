"""The repository checks fail on what they exist to catch: each test copies the files a check reads
into a temporary tree, plants one violation, and expects the check to name it and exit 1. Without
these, a check that had stopped matching anything would pass for ever."""

import os
import shutil
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.normpath(os.path.join(HERE, "..", ".."))
CHECK_LAYERS = os.path.join(HERE, "check_layers.py")
CHECK_REFERENCES = os.path.join(HERE, "check_references.py")
# Not copied: build trees, git's own folder, what runs leave behind.
NOT_COPIED = shutil.ignore_patterns("build*", ".git", "__pycache__", "results", "*.pyc")


def run(check, tree):
    result = subprocess.run([sys.executable, check, tree], capture_output=True, text=True)
    return result.returncode, result.stdout + result.stderr


@pytest.fixture()
def tree(tmp_path):
    """A copy of the repository without git (the checks then walk its files)."""
    copy = tmp_path / "repo"
    shutil.copytree(REPO, copy, ignore=NOT_COPIED)
    return str(copy)


def append(tree, path, text):
    with open(os.path.join(tree, path), "a", encoding="utf-8") as f:
        f.write(text)


def test_the_copies_are_clean(tree):
    # The planted violations below are the only ones: the copied tree passes both checks.
    assert run(CHECK_LAYERS, tree)[0] == 0
    assert run(CHECK_REFERENCES, tree)[0] == 0


@pytest.mark.parametrize(
    "path, include, refusal",
    [
        # The physics core includes Simbody.
        ("plugin/include/musclesim/physics/Excitation.h", "#include <Simbody.h>\n",
         "layer 'physics' may not include Simbody"),
        # A lower layer includes a higher one.
        ("plugin/src/simbody/MusclePath.cpp", '#include "musclesim/simulation/Simulation.h"\n',
         "layer 'simbody' may not include simulation"),
        # The generic integrators include the muscle's model.
        ("plugin/src/integrators/StepControl.cpp", '#include "musclesim/model/BuiltModel.h"\n',
         "layer 'integrators' may not include model"),
        # The embedding example reaches past musclesim::plugin into the file formats.
        ("apps/examples/EmbedMuscle.cpp", '#include "musclesim/io/Sto.h"\n',
         "layer 'example' may not include io"),
        # A library the table does not name.
        ("plugin/src/base/NumberText.cpp", "#include <boost/format.hpp>\n",
         "not a layer or library the table knows"),
    ],
)
def test_the_layer_check_catches_a_forbidden_include(tree, path, include, refusal):
    append(tree, path, include)
    code, output = run(CHECK_LAYERS, tree)
    assert code == 1, output
    assert path in output and refusal in output, output


def test_the_layer_check_follows_the_table(tree):
    # The table is the rule: allowing physics to include Simbody there makes the same include pass.
    append(tree, "plugin/include/musclesim/physics/Excitation.h", "#include <Simbody.h>\n")
    table = os.path.join(tree, "docs", "ARCHITECTURE.md")
    with open(table, encoding="utf-8") as f:
        text = f.read()
    row = "(the stretch test's ramp and hold) | `base`, `std` |"
    assert row in text
    with open(table, "w", encoding="utf-8") as f:
        f.write(text.replace(row, "(the stretch test's ramp and hold) | `base`, `Simbody`, `std` |"))
    assert run(CHECK_LAYERS, tree)[0] == 0


# The planted texts are assembled from parts so that this file itself cites nothing forbidden.
@pytest.mark.parametrize(
    "planted, refusal",
    [
        ("// see " + "MODEL" + "_SPEC §3.4\n", "an internal design note"),
        ("// from ../" + "sha" + "red/reference/README.md\n", "workspace is not part of the repository"),
        ("// ten times the " + "iss" + "ue's bound\n", "tracker is not part of the repository"),
        ("// the curve's rules (docs/CURVES_EXPLAINED.md)\n", "no such file in the repository"),
        ("// as in plugin/src/physics/NoSuchFile.cpp\n", "no such file in the repository"),
        ("// docs/PHYSICS.md §42 says why\n", "has no section 42"),
    ],
)
def test_the_reference_check_catches_what_a_reader_cannot_follow(tree, planted, refusal):
    append(tree, "plugin/src/physics/MillardMuscle.cpp", planted)
    code, output = run(CHECK_REFERENCES, tree)
    assert code == 1, output
    assert "plugin/src/physics/MillardMuscle.cpp" in output and refusal in output, output


def test_the_reference_check_reads_markdown_links(tree):
    append(tree, "docs/PHYSICS.md", "\nSee [the old page](OLD_PAGE.md).\n")
    code, output = run(CHECK_REFERENCES, tree)
    assert code == 1 and "docs/PHYSICS.md" in output and "OLD_PAGE.md" in output, output
