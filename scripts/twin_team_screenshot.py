"""docs/twin.md's picture of a team (docs/twin-team.png): the experiment run by cells/team.toml
in the twin page as operator anna sees it, both robots on their bases; headless Chromium
1280x720 with WebGL in SwiftShader.

Usage: python scripts/twin_team_screenshot.py [OUT.png]   (default docs/twin-team.png)
"""

import sys
from pathlib import Path

from measurements.cell import team_twin_screenshot
from measurements.core import ROOT

out = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "docs" / "twin-team.png"
team_twin_screenshot(out)
print(f"wrote {out} ({out.stat().st_size / 1000:.0f} kB)")
