"""docs/twin.md's picture (docs/twin.png): the experiment in the twin page, headless Chromium
1280x720 with WebGL in SwiftShader, its first step active.

Usage: python scripts/twin_screenshot.py [OUT.png]   (default docs/twin.png)
"""

import sys
from pathlib import Path

from measurements.cell import twin_screenshot
from measurements.core import ROOT

out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "twin.png"
twin_screenshot(out)
print(f"wrote {out} ({out.stat().st_size / 1000:.0f} kB)")
