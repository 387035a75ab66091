"""The API reference (``docs/build_api.py``, pdoc) builds and has the pages of the physics modules."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.mark.slow
def test_api_reference_builds(tmp_path):
    pytest.importorskip("pdoc")
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(ROOT), os.environ.get("PYTHONPATH", "")]),
               MPLBACKEND="Agg")
    done = subprocess.run([sys.executable, str(ROOT / "docs" / "build_api.py"), str(tmp_path)], env=env,
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "index.html").exists()
    for page in ("seakeeping", "hydrodynamics", "seastate"):
        html = (tmp_path / "hullblend" / f"{page}.html").read_text(encoding="utf-8")
        assert f"hullblend.{page}" in html
    evaluation = (tmp_path / "hullblend" / "seakeeping" / "evaluation.html").read_text(encoding="utf-8")
    assert 'id="parameters"' in evaluation  # the numpydoc sections rendered as such


def test_api_script_lists_only_public_modules():
    spec = importlib.util.spec_from_file_location("build_api", ROOT / "docs" / "build_api.py")
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    names = mod.modules()
    assert names[0] == "hullblend" and {"hullblend.seakeeping", "hullblend.hydrodynamics"} <= set(names)
    assert not [n for n in names if any(p.startswith("_") for p in n.split("."))]
