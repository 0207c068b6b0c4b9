# kbsearch scenario generate --objects 4 --seed 202 --layout corridor --name search02
name: search02
seed: 399595374
aoi: [9.0, 7.0]
robot: [0.722, 5.395, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [4.069, 6.153, 4.807]
- shape: TallPillar
  pose: [0.641, 3.837, 3.011]
- shape: StepL
  pose: [8.141, 1.469, 1.419]
- shape: LongCrate
  pose: [0.688, 0.999, 3.156]
obstacles:
- size: [3.65, 0.6, 1.0]
  pose: [3.635, 2.852, 0.0]
- size: [1.57, 0.6, 1.0]
  pose: [7.232, 2.852, 0.0]
- size: [1.88, 0.6, 1.0]
  pose: [2.746, 4.673, 0.0]
- size: [1.72, 0.6, 1.0]
  pose: [7.16, 4.673, 0.0]
