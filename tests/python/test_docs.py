"""docs/python.md runs: its ```python blocks, in order, in one namespace,
in a scratch folder, with TREE naming the synthetic subject's repository."""
import os
import re

from conftest import SOURCE_DIR


def test_every_code_block_of_docs_python_md_runs(tree, tmp_path, monkeypatch):
    text = (SOURCE_DIR / "docs" / "python.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert len(blocks) >= 12
    monkeypatch.chdir(tmp_path)
    namespace = {"TREE": str(tree)}
    for number, block in enumerate(blocks, 1):
        try:
            exec(compile(block, f"docs/python.md block {number}", "exec"), namespace)
        except Exception as error:
            raise AssertionError(f"docs/python.md block {number} failed:\n{block}") from error
    assert os.listdir(tmp_path)  # the walk writes its outputs here
