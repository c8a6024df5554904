#!/usr/bin/env python3
"""Seed corpus for the import fuzz target: every .glb under assets/ as it is, and every .gltf
with its external buffers embedded as base64 data: URIs (images too while the file stays under
--max-bytes; otherwise they stay external and fail to load, which the importer reports as a
warning), so that the importer can read them from bytes alone. A .glb over --max-bytes is left
out: large inputs slow every execution. usage: tools/fuzz/seed.py OUT_DIR [--max-bytes N]"""
import base64, json, pathlib, sys, hashlib

root = pathlib.Path(__file__).resolve().parents[2]
out = pathlib.Path(sys.argv[1])
limit = int(sys.argv[sys.argv.index("--max-bytes") + 1]) if "--max-bytes" in sys.argv else 1 << 20
out.mkdir(parents=True, exist_ok=True)
written = 0
for path in sorted((root / "assets").rglob("*")):
    if path.suffix == ".glb":
        data = path.read_bytes()
    elif path.suffix == ".gltf":
        doc = json.loads(path.read_text())
        def embed(keys):
            for key in keys:
                for item in doc.get(key, []):
                    uri = item.get("uri")
                    if uri and not uri.startswith("data:"):
                        file = path.parent / uri
                        mime = "application/octet-stream" if key == "buffers" else "image/png"
                        item["uri"] = f"data:{mime};base64," + base64.b64encode(file.read_bytes()).decode()
        embed(["buffers"])
        data = json.dumps(doc).encode()
        with_images = json.loads(data)
        doc = with_images
        embed(["images"])
        if len(json.dumps(doc)) <= limit:
            data = json.dumps(doc).encode()
    else:
        continue
    if len(data) > limit:
        continue
    name = hashlib.sha1(data).hexdigest()[:16] + path.suffix
    (out / name).write_bytes(data)
    written += 1
print(f"{written} seeds in {out}")
