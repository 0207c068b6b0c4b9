# kbsearch scenario generate --objects 7 --seed 205 --layout corridor --shapes search-shapes.ttl --name search05
name: search05
seed: 1157715888
aoi: [9.0, 7.0]
robot: [0.614, 5.439, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [4.33, 2.262, 3.293]
- shape: LanternTwinBack
  pose: [8.57, 3.291, 3.069]
- shape: CyanPost
  pose: [0.551, 2.433, 4.434]
- shape: RedPost
  pose: [6.499, 6.121, 4.825]
- shape: TwinBlueFront
  pose: [4.313, 6.466, -0.262]
- shape: BoxTwinLeft
  pose: [5.499, 6.449, 1.577]
- shape: Lantern
  pose: [3.325, 2.522, 4.882]
obstacles:
- size: [1.15, 0.6, 1.0]
  pose: [2.168, 2.133, 0.0]
- size: [3.0, 0.6, 1.0]
  pose: [6.569, 2.133, 0.0]
- size: [2.45, 0.6, 1.0]
  pose: [2.822, 4.0, 0.0]
- size: [1.25, 0.6, 1.0]
  pose: [7.443, 4.0, 0.0]
shapes: [search-shapes.ttl]
