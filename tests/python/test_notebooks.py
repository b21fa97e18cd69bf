"""The example notebooks, executed headless (jupyter nbconvert --execute) so that they cannot rot."""
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[2] / "examples" / "notebooks"


@pytest.mark.parametrize("name, figures", [("paper_tables.ipynb", 3), ("diagnose_recording.ipynb", 3)])
def test_notebook_executes(name, figures, tmp_path):
    jupyter = shutil.which("jupyter")
    assert jupyter, "jupyter is not installed (Debian: jupyter-nbconvert, python3-ipykernel)"
    # The kernel runs this interpreter (the environment hexaglide is installed in):
    # scripts/python-tests.sh installs it as the kernel spec HEXAGLIDE_NOTEBOOK_KERNEL.
    kernel = os.environ.get("HEXAGLIDE_NOTEBOOK_KERNEL")
    assert kernel, "set HEXAGLIDE_NOTEBOOK_KERNEL to a kernel spec of this environment (scripts/python-tests.sh)"
    # Headless: Agg for anything outside the notebooks, which select the inline backend (PNG
    # figures in the executed notebook, no display).
    env = dict(os.environ, MPLBACKEND="Agg", JUPYTER_PATH=str(Path(sys.prefix) / "share" / "jupyter"),
               PYDEVD_DISABLE_FILE_VALIDATION="1")
    r = subprocess.run(
        [jupyter, "nbconvert", "--to", "notebook", "--execute", f"--ExecutePreprocessor.kernel_name={kernel}",
         "--ExecutePreprocessor.timeout=600", "--output-dir", str(tmp_path), str(NOTEBOOKS / name)],
        capture_output=True, text=True, cwd=NOTEBOOKS, env=env, timeout=900)
    assert r.returncode == 0, r.stderr[-4000:]
    executed = json.loads((tmp_path / name).read_text())
    images = [o for c in executed["cells"] if c["cell_type"] == "code" for o in c.get("outputs", [])
              if "image/png" in o.get("data", {})]
    assert len(images) >= figures, f"{len(images)} figures drawn, expected {figures}"
