"""Small HTML helpers shared by the report's sections (no scripts, no URLs: images are data URIs)."""

from __future__ import annotations

import base64
import html


def img_tag(png: bytes, alt: str) -> str:
    """An ``<img>`` with the PNG embedded as a base64 data URI."""
    data = base64.b64encode(png).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'
