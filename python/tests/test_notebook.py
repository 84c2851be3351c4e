"""examples/paper.ipynb runs headlessly from top to bottom with no error cell."""
import os

import nbclient
import nbformat

from conftest import ROOT


def test_the_paper_notebook_executes_without_an_error_cell(monkeypatch):
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's inline backend draws the figures
    path = os.path.join(ROOT, "examples", "paper.ipynb")
    nb = nbformat.read(path, as_version=4)
    nbclient.NotebookClient(nb, timeout=900, kernel_name="python3",
                            resources={"metadata": {"path": os.path.dirname(path)}}).execute()
    errors = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if o.output_type == "error"]
    assert errors == []
    figures = [o for c in nb.cells if c.cell_type == "code" for o in c.outputs if "image/png" in o.get("data", {})]
    assert len(figures) == 4  # Example 1, Example 2, mu(t), the campaign
