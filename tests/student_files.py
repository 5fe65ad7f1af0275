"""Student files for the tests of what a student sees (tests/test_student_view.py and the
browser tests): a chapter module with a known set of exercises left undone."""
from __future__ import annotations

import ast
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def mixed_chapter(folder: Path, stubbed: str) -> set[str]:
    """Write folder/chNN.py: solutions/chNN.py with the functions of Exercise `stubbed` ("2.1")
    taken from the stub, so that exercise is not started and every other one is solved;
    return those functions' names."""
    name = f"ch{int(stubbed.split('.')[0]):02d}.py"
    stub = (ROOT / "exercises" / name).read_text()
    tree = ast.parse(stub)
    names, parts = set(), []
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and re.search(
                rf"NotImplementedError\(['\"]Exercise {re.escape(stubbed)}\b",
                ast.get_source_segment(stub, node)):
            names.add(node.name)
            parts.append(ast.get_source_segment(stub, node))
    text = (ROOT / "solutions" / name).read_text() + "\n\n" + "\n\n".join(parts) + "\n"
    (folder / name).write_text(text)
    return names
