"""Run files (kinopt.formats.runfile): what `kinopt plan / track / mpc --save` write and
`kinopt view --play` reads back, and clear errors for files that are not run files."""

from __future__ import annotations

import numpy as np
import pytest

from kinopt import KinoptError
from kinopt.cli import main
from kinopt.formats.runfile import load_run, save_run


def test_a_run_round_trips(tmp_path, rng) -> None:
    q = rng.normal(size=(7, 3))
    save_run(tmp_path / "r.npz", q, 0.02, "a test")
    back, dt = load_run(tmp_path / "r.npz", 3)
    np.testing.assert_array_equal(back, q)
    assert dt == 0.02


def test_bad_run_files_are_refused_with_the_reason(tmp_path) -> None:
    with pytest.raises(KinoptError, match=r"\.npz archive"):
        save_run(tmp_path / "r.csv", np.zeros((2, 2)), 0.1)
    with pytest.raises(KinoptError, match="finite"):
        save_run(tmp_path / "r.npz", np.full((2, 2), np.nan), 0.1)
    with pytest.raises(KinoptError, match="dt"):
        save_run(tmp_path / "r.npz", np.zeros((2, 2)), 0.0)
    with pytest.raises(KinoptError, match="cannot be read"):
        load_run(tmp_path / "missing.npz", 2)
    (tmp_path / "text.npz").write_text("not an archive")
    with pytest.raises(KinoptError, match=r"not a \.npz archive"):
        load_run(tmp_path / "text.npz", 2)
    np.save(tmp_path / "bare.npy", np.zeros((2, 2)))
    with pytest.raises(KinoptError, match=r"not a \.npz archive"):
        load_run(tmp_path / "bare.npy", 2)
    np.savez(tmp_path / "other.npz", x=np.zeros(2))
    with pytest.raises(KinoptError, match="'q' and 'dt'"):
        load_run(tmp_path / "other.npz", 2)
    save_run(tmp_path / "r.npz", np.zeros((4, 3)), 0.1)
    with pytest.raises(KinoptError, match=r"\(T, 2\)"):
        load_run(tmp_path / "r.npz", 2)


def test_plan_and_track_save_their_configurations(tmp_path, capsys) -> None:
    plan = tmp_path / "plan.npz"
    assert main(["plan", "--lengths", "3,2,1,1", "--start", "0.3,0.3,0.3,0.3", "--target", "2,3",
                 "--stages", "5",
                 "--save", str(plan)]) == 0  # fmt: skip
    q, dt = load_run(plan, 4)  # the plan's time-optimal trajectory, every 10 ms
    assert q.shape[1] == 4 and q.shape[0] > 6 and dt == 0.01
    np.testing.assert_allclose(q[0], [0.3] * 4, atol=1e-12)
    track = tmp_path / "track.npz"
    assert main(["track", "--lengths", "3,2,1,1", "--steps", "20", "--save", str(track)]) == 0
    q, dt = load_run(track, 4)
    assert q.shape == (20, 4) and dt == 0.01
    capsys.readouterr()
    assert main(["track", "--lengths", "3,2,1,1", "--steps", "20", "--save", "x.txt"]) == 2
    assert ".npz" in capsys.readouterr().err
