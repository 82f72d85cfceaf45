"""The cell's two web pages, served by the HTTP door: the operator screen (`screen/`) and the
digital twin (`twin/`, with three.js and iwer vendored in `twin/vendor/` beside their licences),
and the twin's scene (`scene`: the cell's geometry as the page draws it).

May import `cell.robots` (the arm's kinematics and a step's poses), `hrc.cellfile` and the task
model; nothing of the executive or the doors.
"""

from pathlib import Path

# the operator screen: index.html, its script, style; door.js, how both pages call the doors;
# team.js, how both read who does what in a team
SCREEN = Path(__file__).with_name("screen")
TWIN = Path(__file__).with_name("twin")  # the digital twin's page, its scripts, three.js, iwer
