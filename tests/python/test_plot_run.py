"""The picture script frames the failure pattern on the specimen (issue #17 item 3): a
test on the axis limits it sets, not on pixels."""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "tools"))
import plot_run  # noqa: E402


def test_an_ejected_disc_does_not_stretch_the_frame():
    rng = np.random.default_rng(3)
    x0, y0 = rng.uniform(0.5, 9.5, 400), rng.uniform(0.5, 19.5, 400)   # a 10 x 20 mm specimen
    r0 = np.full(400, 0.5)
    x, y, r = x0.copy(), y0.copy(), r0.copy()
    x[7], y[7] = 900.0, 10.0            # one disc flew off to the right
    y[:] *= 0.98                        # the rest took 2% axial strain
    xmin, xmax, ymin, ymax, inside = plot_run.frame_limits(x, y, r, x0, y0, r0)
    # The view is the specimen plus 8% of its longer side (about 1.6 mm), not 900 mm wide.
    pad = 0.08 * ((y0 + r0).max() - (y0 - r0).min())
    assert 1.5 < pad < 1.65
    assert abs(xmin - (x0 - r0).min() + pad) < 1e-9 and abs(xmax - (x0 + r0).max() - pad) < 1e-9
    assert abs(ymin - (y0 - r0).min() + pad) < 1e-9 and abs(ymax - (y0 + r0).max() - pad) < 1e-9
    assert xmax - xmin < 15
    assert not inside[7] and inside.sum() == 399
