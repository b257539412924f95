"""The live view in a real sumo-gui (under Xvfb): colours, markers and the screenshot, read back as pixels."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from sumo_ai2.sim._libsumo import gui_active, libsumo
from sumo_ai2.sim.gui import RISK_COLOURS, VIEW, ConflictMark, LiveView, risk_class
from sumo_ai2.sim.session import SumoSession

ROOT = Path(__file__).resolve().parents[2]


def test_risk_classes_follow_the_fixed_scale():
    p = np.array([0.0, 0.0999, 0.1, 0.29, 0.3, 0.5, 0.69, 0.7, 0.9, 1.0])
    np.testing.assert_array_equal(risk_class(p), [0, 0, 1, 1, 2, 3, 3, 4, 5, 5])
    assert len(RISK_COLOURS) == 6


def test_mark_label_and_severity():
    m = ConflictMark("a.1", "b.2", "rear-end", 0.0, 0.0, min_hfttc_s=1.234, min_ttc_s=float("inf"))
    assert m.label() == "a.1 / b.2 rear-end, HF-TTC 1.2 s"
    assert m.severity_s == pytest.approx(1.234)
    assert ConflictMark("a", "b", "crossing", 0, 0, None, 2.0).severity_s == 2.0


def _pixel(image: Image.Image, boundary, x: float, y: float) -> tuple[int, int]:
    (x0, y0), (x1, y1) = boundary
    w, h = image.size
    return int(round((x - x0) / (x1 - x0) * (w - 1))), int(round((y1 - y) / (y1 - y0) * (h - 1)))


def _near(image: Image.Image, px: tuple[int, int], colour, radius: int = 4) -> bool:
    arr = np.asarray(image.convert("RGB"), dtype=np.int16)
    x, y = px
    patch = arr[max(0, y - radius):y + radius + 1, max(0, x - radius):x + radius + 1].reshape(-1, 3)
    return bool((np.abs(patch - np.array(colour[:3])).max(axis=1) <= 30).any())


def test_vehicles_carry_their_risk_colour_and_the_view_follows_the_conflict(tmp_path, display):
    shot = tmp_path / "view.png"
    with SumoSession(sumocfg=ROOT / "routes" / "incident.sumocfg", gui=True, seed=42) as session:
        assert gui_active()
        api = libsumo()
        while session.time_s < 60.0:
            session.step()
        ego = api.vehicle.getIDList()[0]
        x, y = api.vehicle.getPosition(ego)
        others = [v for v in api.vehicle.getIDList() if v != ego]
        foe = min(others, key=lambda v: np.hypot(*(np.subtract(api.vehicle.getPosition(v), (x, y)))))
        view = LiveView()
        view.update(session.time_s, {ego: 0.95, foe: 0.55}, [ConflictMark(ego, foe, "rear-end", x, y, 1.0, 2.0)])
        assert api.gui.getOffset(VIEW) == pytest.approx((x, y), abs=0.5)  # centred on the conflict
        assert api.vehicle.getColor(ego) == RISK_COLOURS[5] and api.vehicle.getColor(foe) == RISK_COLOURS[3]
        assert f"conflict {ego} / {foe}" in api.poi.getIDList()
        assert len([p for p in api.polygon.getIDList() if not p.startswith("legend")]) == 2  # a ring around each
        assert api.poi.getType(f"conflict {ego} / {foe}") == f"{ego} / {foe} rear-end, HF-TTC 1.0 s, TTC 2.0 s"
        api.vehicle.setSpeed(ego, 0.0)  # hold both where they are for the screenshot
        api.vehicle.setSpeed(foe, 0.0)
        boundary = api.gui.getBoundary(VIEW)
        fx, fy = api.vehicle.getPosition(foe)
        view.screenshot(str(shot))
        session.step()
        t = session.time_s
        view.update(t + 1.0, {}, [])  # closed at t + 1: kept for 3 s, its ring removed
        assert f"conflict {ego} / {foe}" in api.poi.getIDList()
        assert [p for p in api.polygon.getIDList() if not p.startswith("legend")] == []  # no ring left
        view.update(t + 3.9, {}, [])
        assert f"conflict {ego} / {foe}" in api.poi.getIDList()
        view.update(t + 4.2, {}, [])
        assert f"conflict {ego} / {foe}" not in api.poi.getIDList()
    assert not gui_active()
    image = Image.open(shot)
    (x0, _), (x1, _) = boundary
    assert 150.0 <= x1 - x0 <= 300.0  # zoomed in on the conflict
    assert _near(image, _pixel(image, boundary, x, y), RISK_COLOURS[5], radius=8)  # SUMO's position: front bumper
    assert _near(image, _pixel(image, boundary, fx, fy), RISK_COLOURS[3], radius=8)


def test_labels_of_marks_close_together_do_not_overlap():
    from sumo_ai2.sim.gui import LABEL_CHAR_PX, declutter

    worst = ConflictMark("a", "b", "rear-end", 100.0, 0.0, 0.5, 0.6)
    near = ConflictMark("c", "d", "rear-end", 125.0, 0.0, 1.2)
    nearer = ConflictMark("e", "f", "rear-end", 100.5, 0.0, 2.0)
    far = ConflictMark("g", "h", "lane-change", 400.0, 0.0, None, 2.5)
    labels = declutter([near, far, nearer, worst], metres_per_px=0.1)  # a full label: 25-33 m wide
    assert labels[worst.key] == worst.label() and labels[far.key] == far.label()
    assert labels[near.key] == "1.2 s"  # the full one would overlap the worst's; its number fits to the side
    half = 0.5 * len(worst.label()) * LABEL_CHAR_PX[0] * 0.1
    assert abs(nearer.x_m - worst.x_m) < half and labels[nearer.key] == ""  # inside the worst's label: no text
