"""Colours, as in the seed: start blue, goal red, path yellow, walls grey, robot light green."""

FREE = (246, 246, 242)
WALL = (112, 112, 112)
INFLATED = (200, 182, 182)
EXPLORED = (214, 228, 248)
PATH = (242, 202, 0)
START = (40, 90, 230)
GOAL = (220, 40, 40)
ROBOT = (144, 238, 144)
ROBOT_EDGE = (40, 120, 40)
TRAIL = (60, 160, 60)
WAYPOINT = (230, 120, 0)
REPORTED = (150, 70, 220)     # what the robot reports: purple, apart from the waypoints' orange
CONTACT = (235, 40, 40)       # robot-sim's true pose and the wall point it touched
REPORTED_TRAIL = (120, 60, 190)
GRID_LINE = (222, 222, 218)
BACKGROUND = (40, 42, 48)
STATUS_OK = "#d8d8d8"

FAINT_WALL = (206, 206, 200)  # Explore mode: a wall of the true map not seen yet
RAY = (250, 120, 200)

# cost levels 2..9 (the terrain brush; a cost over 9 shows as 9): sand to dark brown
COST_RAMP = [(240, 228, 196), (232, 212, 168), (222, 194, 140), (210, 174, 114),
             (196, 152, 92), (178, 128, 72), (156, 104, 56), (130, 82, 44)]

# the same levels where the search explored them: tinted towards EXPLORED, still told apart
COST_EXPLORED = [tuple((2 * c + e) // 3 for c, e in zip(rgb, EXPLORED)) for rgb in COST_RAMP]

# palette indices of the cached map image
PALETTE = [FREE, WALL, INFLATED, EXPLORED, PATH, FAINT_WALL, *COST_RAMP, *COST_EXPLORED]
I_FREE, I_WALL, I_INFLATED, I_EXPLORED, I_PATH, I_FAINT = range(6)
I_COST = [I_FREE, I_FREE] + list(range(6, 6 + len(COST_RAMP)))  # by level 0..9
# what an explored cell shows, by the index under it: a cost cell keeps its level, tinted
EXPLORED_OVER = bytes(i + len(COST_RAMP) if 6 <= i < 6 + len(COST_RAMP) else I_EXPLORED
                      for i in range(256))
# the plots (Tuning, Plots): axes, grid lines, labels, and the series
PLOT_AXIS, PLOT_GRID, PLOT_TEXT = (150, 150, 160), (60, 62, 70), (220, 220, 225)
PLOT_LEFT, PLOT_RIGHT = (90, 170, 250), (250, 150, 70)
PLOT_OTHER, PLOT_BATTERY = (120, 220, 120), (230, 210, 90)
PARTICLE = (20, 150, 160)     # the localizer's particles, its estimate and its spread: teal
SCAN = (230, 50, 120)         # the lidar's returns, drawn from the estimate
TRUE_POSE = (90, 90, 90)      # robot-sim's true pose: grey, apart from what the robot believes
