"""examples/python/foot_trajectory.py runs and writes a picture of the size it asks for."""

import os
import subprocess
import sys

from conftest import SOURCE_DIR


def test_foot_trajectory_example_writes_its_png(tmp_path):
    out = tmp_path / "feet.png"
    script = SOURCE_DIR / "examples" / "python" / "foot_trajectory.py"
    result = subprocess.run([sys.executable, str(script), "--samples", "50", "--out", str(out)],
                            capture_output=True, text=True, timeout=120, env=dict(os.environ, MPLBACKEND="Agg"))
    assert result.returncode == 0, result.stderr
    assert "2 joints x 50 samples" in result.stdout
    import matplotlib.image

    picture = matplotlib.image.imread(str(out))
    assert picture.shape[:2] == (400, 1000)  # figsize (10, 4) at 100 dpi
    assert picture.std() > 0.05  # not a blank canvas
