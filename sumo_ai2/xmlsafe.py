"""XML inputs we parse ourselves refuse entity declarations (no entity expansion, no billion laughs).

SUMO's files never need a DTD with ``<!ENTITY>``; a file that declares entities is refused with a one-line
error before any parser (lxml, sumolib's expat-based reader, or SUMO itself) sees it. The declarations can
only stand in the prolog, before the root element, so only the bytes up to the first element are read.
"""

from __future__ import annotations

import gzip
import re
from pathlib import Path

from sumo_ai2.errors import UserError

_ROOT = re.compile(rb"<(?![?!])")
_PROLOG_MAX = 1 << 20


def refuse_entities(path: str | Path, role: str = "XML") -> None:
    """UserError if ``path`` (plain or ``.gz``) declares an entity in its prolog (or has a prolog over 1 MiB)."""
    path = Path(path)
    opener = gzip.open if path.suffix == ".gz" else open
    try:
        with opener(path, "rb") as f:
            head = b""
            while len(head) < _PROLOG_MAX:
                chunk = f.read(65536)
                if not chunk:
                    break
                head += chunk
                if _ROOT.search(_strip(head)):
                    break
    except (OSError, EOFError) as exc:  # EOFError: a truncated .gz
        raise UserError(f"{role} file {path}: cannot read: {getattr(exc, 'strerror', None) or exc}") from None
    prolog = _strip(head)
    m = _ROOT.search(prolog)
    if m is None and len(head) >= _PROLOG_MAX:
        raise UserError(f"{role} file {path}: no root element in the first 1 MiB; refused")
    if b"<!ENTITY" in (prolog if m is None else prolog[:m.start()]).upper():
        raise UserError(f"{role} file {path}: declares XML entities (<!ENTITY>); refused, SUMO files need none")


def _strip(data: bytes) -> bytes:
    """The bytes with comments removed (a comment may mention <!ENTITY> harmlessly)."""
    return re.sub(rb"<!--.*?-->", b"", data, flags=re.S)
