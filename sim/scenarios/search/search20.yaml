# kbsearch scenario generate --objects 10 --seed 220 --aoi 18,12 --layout corridor --shapes search-shapes.ttl --name search20
name: search20
seed: 1613665889
aoi: [18.0, 12.0]
robot: [0.722, 10.71, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [11.249, 2.254, 0.18]
- shape: CyanPost
  pose: [7.466, 1.075, 4.742]
- shape: TwinOrange
  pose: [5.771, 7.686, 1.375]
- shape: LanternTwinBack
  pose: [0.794, 5.976, 4.508]
- shape: RedPost
  pose: [11.953, 0.466, 1.696]
- shape: BoxTwinBack
  pose: [2.176, 11.05, 4.833]
- shape: GreenCube
  pose: [11.696, 7.002, 1.318]
- shape: StepL
  pose: [5.982, 1.234, 0.012]
- shape: RedPost
  pose: [2.208, 2.313, 4.952]
- shape: BoxTwinBack
  pose: [3.941, 0.766, 1.784]
obstacles:
- size: [3.65, 0.6, 1.0]
  pose: [3.398, 4.019, 0.0]
- size: [7.34, 0.6, 1.0]
  pose: [10.02, 4.019, 0.0]
- size: [2.08, 0.6, 1.0]
  pose: [15.839, 4.019, 0.0]
- size: [1.26, 0.6, 1.0]
  pose: [2.2, 5.973, 0.0]
- size: [10.79, 0.6, 1.0]
  pose: [9.155, 5.973, 0.0]
- size: [1.19, 0.6, 1.0]
  pose: [16.281, 5.973, 0.0]
- size: [2.29, 0.6, 1.0]
  pose: [2.728, 9.136, 0.0]
- size: [2.76, 0.6, 1.0]
  pose: [6.549, 9.136, 0.0]
- size: [8.04, 0.6, 1.0]
  pose: [12.981, 9.136, 0.0]
shapes: [search-shapes.ttl]
