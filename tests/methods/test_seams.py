"""No seam at cube-face borders; and the test finds one when the fix is off."""

from __future__ import annotations

import numpy as np
import pytest

from pvenvmap.tools import regimes


@pytest.mark.parametrize("resolution", [32, 64])
def test_no_seam_with_fix_and_seam_without(resolution):
    border_fixed, interior_fixed = regimes.seam_errors(True, resolution)
    border_broken, _ = regimes.seam_errors(False, resolution)
    assert len(border_fixed) > 50
    # with the fix, face borders look like face interiors
    assert np.percentile(border_fixed, 99) < max(2.5 * np.percentile(interior_fixed, 99), 0.06)
    # without it, texels of the neighbouring atlas slot bleed in along the borders
    assert np.mean(border_broken > 0.15) > 5 * max(np.mean(border_fixed > 0.15), 0.002)
