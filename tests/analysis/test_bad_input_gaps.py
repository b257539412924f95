"""The last bad-input gaps: XML entity declarations are refused unexpanded, an impossible --out is exit 2."""

import pytest

from sumo_ai2.cli import main
from sumo_ai2.paths import repo_root

LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE lolz [
  <!ENTITY lol "lol">
  <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
  <!ENTITY lol3 "&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;&lol2;">
  <!ENTITY lol4 "&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;&lol3;">
  <!ENTITY lol5 "&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;&lol4;">
  <!ENTITY lol6 "&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;&lol5;">
  <!ENTITY lol7 "&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;&lol6;">
  <!ENTITY lol8 "&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;&lol7;">
  <!ENTITY lol9 "&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;&lol8;">
]>
"""
NET = repo_root() / "networks/highway/highway.net.xml"
ROUTES = repo_root() / "routes/free.rou.xml"


def cfg(tmp_path, net, routes, prolog=""):
    path = tmp_path / "s.sumocfg"
    path.write_text(f'{prolog}<configuration><input><net-file value="{net}"/><route-files value="{routes}"/>'
                    '</input></configuration>')
    return path


def one_line_exit_2(capsys, *args):
    rc = main(["run", "--no-progress", *args])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip() and "pyarrow" not in ln
           and "matching pyarrow" not in ln]
    assert rc == 2 and len(err) == 1, err
    return err[0]


@pytest.mark.parametrize("which", ["configuration", "network", "route"])
def test_entity_declarations_are_refused_unexpanded(tmp_path, capsys, which):
    net, routes = NET, ROUTES
    if which == "network":
        net = tmp_path / "n.net.xml"
        net.write_text(LAUGHS + '<net version="1.20"><location netOffset="0,0"/><lolz>&lol9;</lolz></net>')
    if which == "route":
        routes = tmp_path / "r.rou.xml"
        routes.write_text(LAUGHS + "<routes><!-- &lol9; --></routes>")
    path = cfg(tmp_path, net, routes, LAUGHS if which == "configuration" else "")
    line = one_line_exit_2(capsys, "--scenario", str(path), "--out", str(tmp_path / "out"), "--duration", "1")
    assert "declares XML entities" in line and which in line
    assert not (tmp_path / "out").exists()


def test_a_comment_mentioning_entities_is_fine():
    from sumo_ai2.xmlsafe import refuse_entities

    refuse_entities(NET)  # the shipped files pass
    refuse_entities(repo_root() / "routes/capacity.sumocfg")


@pytest.mark.parametrize("kind", ["file_parent", "system_folder"])
def test_an_impossible_out_is_one_line_exit_2(tmp_path, capsys, kind):
    from pathlib import Path

    if kind == "file_parent":
        blocker = tmp_path / "a_file"
        blocker.write_text("x")
        out = blocker / "run"
    else:
        out = Path("/proc/sumo_ai2_no_such_place/run")  # not writable, not even by root
    line = one_line_exit_2(capsys, "--scenario", "free", "--out", str(out), "--duration", "1")
    assert "cannot create the output folder" in line
