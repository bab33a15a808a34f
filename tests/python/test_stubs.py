"""Every public name has a docstring and a type stub (python/swarmtrack/*.pyi,
linked into the build tree with the package), and help() reads well."""
import ast
import inspect
import pathlib
import pydoc

import pytest

import swarmtrack

MODULES = ["swarmtrack"] + [f"swarmtrack.{name}" for name in (
    "association", "channel", "commandline", "env", "planning", "power", "results", "scenario", "simulation",
    "spaces", "variants")]


def stub_of(module):
    """{top-level name: set of member names} of the module's .pyi beside its .py
    (None for a name the stub imports: its own module's stub has the members)."""
    path = pathlib.Path(module.__file__).with_suffix(".pyi")
    assert path.exists(), f"no stub {path}"
    names = {}
    for node in ast.parse(path.read_text()).body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            members = set()
            for item in getattr(node, "body", []):
                if isinstance(item, ast.FunctionDef):
                    members.add(item.name)
                elif isinstance(item, ast.AnnAssign) and isinstance(item.target, ast.Name):
                    members.add(item.target.id)
            names[node.name] = members
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            names[node.target.id] = set()
        elif isinstance(node, ast.Assign):
            names.update({t.id: set() for t in node.targets if isinstance(t, ast.Name)})
        elif isinstance(node, ast.ImportFrom):
            names.update({(alias.asname or alias.name): None for alias in node.names})
    return names


def own_members(cls):
    for name, value in vars(cls).items():
        if not name.startswith("_") and (callable(value) or isinstance(value, (property, classmethod))
                                         or type(value).__name__ == "instancemethod"):
            yield name, value


@pytest.mark.parametrize("module_name", MODULES)
def test_every_public_name_has_a_docstring_and_a_stub(module_name):
    module = __import__(module_name, fromlist=["_"])
    assert inspect.getdoc(module), module_name
    stub = stub_of(module)
    assert "__all__" in stub
    for name in module.__all__:
        value = getattr(module, name)
        assert name in stub, f"{module_name}.{name} is not in the stub"
        if not (callable(value) or inspect.ismodule(value)):
            continue
        assert inspect.getdoc(value), f"{module_name}.{name} has no docstring"
        if inspect.isclass(value) and value.__module__.startswith("swarmtrack") and stub[name] is not None:
            for member, attribute in own_members(value):
                doc = attribute.__func__.__doc__ if isinstance(attribute, classmethod) else attribute.__doc__
                assert doc and doc.strip(), f"{module_name}.{name}.{member} has no docstring"
                assert member in stub[name], f"{module_name}.{name}.{member} is not in the stub"


def test_the_package_is_typed_and_its_stubs_parse():
    folder = pathlib.Path(swarmtrack.__file__).parent
    assert (folder / "py.typed").exists()
    stubs = sorted(path.name for path in folder.glob("*.pyi"))
    assert len(stubs) == len(MODULES)
    for path in folder.glob("*.pyi"):
        ast.parse(path.read_text())


def test_help_of_simulation_reads_well():
    text = pydoc.render_doc(swarmtrack.Simulation, renderer=pydoc.plaintext)
    assert "valid until the next step" in text
    for phrase in ("UAV positions, (N, 3) float64, m", "Runs one step", "summary.json's dict",
                   "Writes what ``swarmtrack run`` writes"):
        assert phrase in text, phrase
    assert "register_planner" in pydoc.render_doc(swarmtrack.Variants, renderer=pydoc.plaintext)
