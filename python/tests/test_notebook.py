"""examples/paper.ipynb runs headlessly from top to bottom with no error cell, copied to a
folder outside the repository (it finds its files in the package, rescue.examples)."""
import os
import shutil

import nbclient
import nbformat

from conftest import ROOT

CELL_TIMEOUT = 300  # seconds: a cell that loops (or waits) fails instead of hanging the suite


def test_the_paper_notebook_executes_from_a_copy_outside_the_repository(monkeypatch, tmp_path):
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's inline backend draws the figures
    assert os.path.commonpath([str(tmp_path), ROOT]) != ROOT
    path = tmp_path / "paper.ipynb"
    shutil.copy(os.path.join(ROOT, "examples", "paper.ipynb"), path)
    nb = nbformat.read(str(path), as_version=4)
    nbclient.NotebookClient(nb, timeout=CELL_TIMEOUT, kernel_name="python3",
                            resources={"metadata": {"path": str(tmp_path)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert errors == []
    figures = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(figures) == 5  # Example 1, Example 2, isolation and consensus, mu(t), the campaign
