"""The tree keeps the shape docs/design.md describes."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest
import pyvista as pv

import pvenvmap

PACKAGE = Path(pvenvmap.__file__).parent
TESTS = Path(__file__).parent


def _imports(path: Path) -> list[tuple[int, str]]:
    """``(level, module)`` of every import statement in a file."""
    out = []
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            out += [(0, alias.name) for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            out.append((node.level, node.module or ""))
    return out


def test_geometry_is_pure_numpy_by_its_imports():
    allowed = {"__future__", "collections", "dataclasses", "itertools", "math", "numpy", "typing"}
    for path in (PACKAGE / "geometry").glob("*.py"):
        for level, module in _imports(path):
            if level == 0:
                assert module.split(".")[0] in allowed, f"{path.name} imports {module}"
            else:
                assert level == 1, f"{path.name} imports outside geometry: {'.' * level}{module}"


def test_geometry_loads_and_works_with_vtk_and_pyvista_unimportable():
    code = f"""
import importlib, importlib.util, sys
for name in ("vtk", "vtkmodules", "pyvista", "trimesh"):
    sys.modules[name] = None  # any import of them raises ImportError
path = {str(PACKAGE / "geometry")!r}
spec = importlib.util.spec_from_file_location(
    "geometry_alone", path + "/__init__.py", submodule_search_locations=[path]
)
package = importlib.util.module_from_spec(spec)
sys.modules["geometry_alone"] = package
spec.loader.exec_module(package)
for name in ("cube", "spheremap", "sizing", "shape", "camera_rays"):
    importlib.import_module("geometry_alone." + name)
mesh = importlib.import_module("geometry_alone.spheremap").disc_mesh(subdivisions=8)
print(len(mesh.triangles))
"""
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    assert int(result.stdout) > 0


def test_tests_import_the_package_not_each_other():
    for path in TESTS.rglob("*.py"):
        for level, module in _imports(path):
            assert level == 0 or path.name == "__init__.py", f"{path}: relative import"
            assert not module.startswith("tests"), f"{path} imports {module}"


def test_modules_stay_small():
    sizes = {p.relative_to(PACKAGE): len(p.read_text().splitlines()) for p in PACKAGE.rglob("*.py")}
    assert max(sizes.values()) <= 600, sorted(sizes.items(), key=lambda kv: -kv[1])[:3]


def test_shared_code_never_names_a_method():
    """What every method shares asks the method; it never branches on which it is."""
    names = set(pvenvmap.METHODS)
    for module in ("reflector.py", "plotter.py", "diagnostics.py"):
        tree = ast.parse((PACKAGE / module).read_text())
        strings = {
            node.value
            for node in ast.walk(tree)
            if isinstance(node, ast.Constant) and isinstance(node.value, str)
        }
        # docstrings may mention them; code may not compare with them
        compared = {
            s.value
            for node in ast.walk(tree)
            if isinstance(node, ast.Compare)
            for s in [node.left, *node.comparators]
            if isinstance(s, ast.Constant)
        }
        assert not compared & names, f"{module} compares with a method name"
        assert not {s for s in strings if s in names}, f"{module} names a method"


def test_tests_layout_follows_the_package():
    for sub in ("geometry", "render", "methods", "truth", "tools"):
        assert (PACKAGE / sub / "__init__.py").exists()
        assert list((TESTS / sub).glob("test_*.py")), f"no tests/{sub}"


def test_the_leak_check_sees_a_plotter_left_open():
    import conftest

    pl = pv.Plotter(off_screen=True, window_size=(50, 50))
    assert pl in conftest._CENSUS.survivors()
    pl.close()
    del pl
    assert not [p for p in conftest._CENSUS.survivors() if not getattr(p, "_closed", True)]


@pytest.mark.parametrize("name", ["DynamicReflection", "ReflectionOptions"])
def test_public_classes_carry_runnable_examples(name):
    doc = getattr(pvenvmap, name).__doc__
    assert "Examples" in doc and ">>> " in doc  # run by --doctest-modules
