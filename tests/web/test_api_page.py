"""``/api/docs``: the API's listing, served under the app's own Content-Security-Policy."""

from __future__ import annotations

import re

from boomsim.web._api_page import api_page


def test_the_listing_names_every_path_of_the_schema_and_runs_no_script(client) -> None:
    reply = client.get("/api/docs")
    assert reply.status_code == 200
    assert reply.headers["content-type"].startswith("text/html")
    assert "script-src 'self'" in reply.headers["content-security-policy"]
    page = reply.text
    assert "<script" not in page and "cdn" not in page.lower()  # what left FastAPI's page blank
    paths = client.get("/api/openapi.json").json()["paths"]
    assert len(paths) > 10
    for path, item in paths.items():
        for method in item:
            row = re.search(rf">{method.upper()}</td><td><code>{re.escape(path)}</code>", page)
            assert row, (method, path)


def test_the_listing_shows_a_routes_body_fields() -> None:
    schema = {
        "info": {"title": "t", "version": "1"},
        "paths": {
            "/api/x": {
                "post": {
                    "description": "Does x.\n\nMore.",
                    "requestBody": {
                        "content": {
                            "application/json": {"schema": {"$ref": "#/components/schemas/X"}}
                        }
                    },
                }
            }
        },
        "components": {"schemas": {"X": {"properties": {"b": {}, "a": {}}}}},
    }
    page = api_page(schema)
    assert "Does x.<br>body: <code>a, b</code>" in page
    assert "More." not in page  # the first paragraph only


def test_the_listing_escapes_what_the_schema_says() -> None:
    hostile = '<img src=x onerror="alert(1)">'
    schema = {"info": {"title": hostile}, "paths": {"/a": {"get": {"description": hostile}}}}
    page = api_page(schema)
    assert "<img" not in page
    assert "&lt;img src=x onerror=&quot;alert(1)&quot;&gt;" in page


def test_the_listing_shows_docstring_literals_as_code() -> None:
    text = "Fly ``{'a': 1}`` (module docstring), at most :data:`boomsim.x.FRAMES` frames."
    page = api_page({"info": {}, "paths": {"/a": {"get": {"description": text}}}})
    assert "Fly <code>{&#x27;a&#x27;: 1}</code>, at most <code>FRAMES</code> frames." in page


def test_the_pages_catch_radius_is_the_models():
    """readable.js words a flight's verdict with the catch radius of the CLI's message."""
    import re
    from importlib import resources

    from boomsim.models.common import CATCH_RADIUS_M

    text = resources.files("boomsim.web").joinpath("static", "readable.js").read_text()
    (value,) = re.findall(r"const CATCH_RADIUS_M = ([\d.]+);", text)
    assert float(value) == CATCH_RADIUS_M
