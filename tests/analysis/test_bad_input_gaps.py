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


@pytest.mark.parametrize("where", ["file_parent", "system_folder"])
def test_every_command_out_that_cannot_be_written_is_one_line_exit_2(tmp_path, capsys, where):
    """Every output goes through the atomic writer, so any command's impossible --out is a one-line error
    (here export-trj and validate's JSON writer)."""
    from pathlib import Path

    from sumo_ai2.atomic import atomic_write_text
    from sumo_ai2.errors import UserError

    if where == "file_parent":
        (tmp_path / "f").write_text("x")
        target = tmp_path / "f" / "out.trj"
    else:
        target = Path("/proc/sumo_ai2_no_such_place/out.trj")
    fcd = tmp_path / "fcd.xml"
    fcd.write_text('<fcd-export><timestep time="0.00"><vehicle id="a" x="1" y="2" z="0" angle="90" speed="1" '
                   'lane="e_0" pos="3" slope="0"/></timestep></fcd-export>')
    rc = main(["export-trj", str(fcd), "--out", str(target)])
    err = [ln for ln in capsys.readouterr().err.splitlines() if ln.strip()]
    assert rc == 2 and len(err) == 1 and "cannot write there" in err[0]
    with pytest.raises(UserError, match="cannot write there"):
        atomic_write_text(target.with_suffix(".json"), "{}")
