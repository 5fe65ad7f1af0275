"""Dump the PNG outputs of a notebook to a folder, named by cell tag or index (for looking at)."""
import base64
import json
import sys
from pathlib import Path

nb_path, out = Path(sys.argv[1]), Path(sys.argv[2] if len(sys.argv) > 2 else "/tmp/nbfigs")
out.mkdir(parents=True, exist_ok=True)
nb = json.loads(nb_path.read_text())
for k, cell in enumerate(nb["cells"]):
    tags = cell.get("metadata", {}).get("tags", [])
    for j, o in enumerate(cell.get("outputs", [])):
        png = o.get("data", {}).get("image/png")
        if png:
            name = f"{nb_path.stem}_{k:02d}_{(tags or ['cell'])[0]}_{j}.png"
            (out / name).write_bytes(base64.b64decode(png))
            print(out / name)
