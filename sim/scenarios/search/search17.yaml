# kbsearch scenario generate --objects 11 --seed 217 --aoi 14,10 --layout corridor --target Lantern --shapes search-shapes.ttl --name search17
name: search17
seed: 1587613355
aoi: [14.0, 10.0]
robot: [0.863, 7.079, 0.0]
target: Lantern
objects:
- shape: Lantern
  pose: [9.813, 8.002, 3.182]
- shape: CyanPost
  pose: [13.371, 9.45, 4.681]
- shape: LongCrate
  pose: [9.707, 3.203, 4.809]
- shape: CyanPost
  pose: [0.616, 9.39, 4.596]
- shape: LanternTwinLeft
  pose: [1.577, 0.552, 3.187]
- shape: LanternTwinLeft
  pose: [13.022, 3.162, 1.635]
- shape: BoxTwinBack
  pose: [3.227, 3.076, 0.135]
- shape: LongCrate
  pose: [7.294, 7.22, 0.127]
- shape: LongCrate
  pose: [3.861, 9.07, 2.92]
- shape: GreenCube
  pose: [0.728, 4.442, 1.438]
- shape: CyanPost
  pose: [2.213, 7.852, 2.962]
obstacles:
- size: [6.55, 0.6, 1.0]
  pose: [5.408, 4.395, 0.0]
- size: [0.63, 0.6, 1.0]
  pose: [9.898, 4.395, 0.0]
- size: [1.47, 0.6, 1.0]
  pose: [12.228, 4.395, 0.0]
- size: [7.72, 0.6, 1.0]
  pose: [5.993, 6.231, 0.0]
- size: [1.91, 0.6, 1.0]
  pose: [12.007, 6.231, 0.0]
- size: [7.81, 0.6, 1.0]
  pose: [5.327, 2.047, 0.0]
- size: [1.61, 0.6, 1.0]
  pose: [12.195, 2.047, 0.0]
shapes: [search-shapes.ttl]
