#!/usr/bin/env python3
"""Checks a running service's answers against docs/api.yaml: every response schema of every read
endpoint, on real data. No OpenAPI validator is packaged for Debian 12; the description's schemas
are JSON Schema 2020-12, which python3-jsonschema checks. Usage: check_api.py BASE_URL RUN_ID RUN_DIR"""
import json
import sys
import urllib.error
import urllib.request
from pathlib import Path

import jsonschema
import yaml

base, run_id, run_dir = sys.argv[1], sys.argv[2], Path(sys.argv[3])
api = yaml.safe_load(open(Path(__file__).resolve().parents[1] / "docs" / "api.yaml"))


def schema_of(path, method, status):
    """The response's schema with the description's components beside it, so that every
    #/components/... reference resolves in it alone (old and new python3-jsonschema alike)."""
    content = api["paths"][path][method]["responses"][str(status)]
    if "$ref" in content:
        content = api["components"]["responses"][content["$ref"].rsplit("/", 1)[1]]
    return dict(content["content"]["application/json"]["schema"], components=api["components"])


def get(url):
    try:
        with urllib.request.urlopen(base + url) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as e:
        return e.code, e.read()


def check(url, path, status=200):
    got, body = get(url)
    assert got == status, (url, got, body[:300])
    value = json.loads(body)
    jsonschema.Draft202012Validator(schema_of(path, "get", status)).validate(value)
    return value


runs = check("/api/runs", "/api/runs")
assert any(r["id"] == run_id for r in runs), runs
check("/api/runs?limit=many", "/api/runs", 400)
detail = check(f"/api/runs/{run_id}", "/api/runs/{id}")
assert "report.html" in detail["artefacts"], detail["artefacts"]
check("/api/runs/no-such-run", "/api/runs/{id}", 404)
series = check("/api/series", "/api/series")
assert series and all(s["points"] for s in series), series[:1]
changes = check("/api/changes", "/api/changes")
check("/api/changes?after=no-such-run", "/api/changes", 404)
status, html = get(f"/api/runs/{run_id}/files/report.html")
assert status == 200 and html == (run_dir / "report.html").read_bytes(), status
print(f"api: {len(runs)} runs, {len(series)} series, {len(changes)} findings; every answer matches docs/api.yaml")
