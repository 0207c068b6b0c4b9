# kbsearch scenario generate --objects 4 --seed 103
name: s3
seed: 1186735208
aoi: [9.0, 7.0]
robot: [0.612, 1.592, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.344, 2.701, 1.515]
- shape: TwinBlueFront
  pose: [0.47, 4.232, 1.425]
- shape: LongCrate
  pose: [0.56, 5.37, 0.293]
- shape: GreenCube
  pose: [8.495, 1.338, 1.55]
obstacles:
- size: [1.32, 0.6, 1.0]
  pose: [2.746, 2.549, 0.0]
- size: [2.04, 0.6, 1.0]
  pose: [5.723, 2.549, 0.0]
- size: [2.35, 0.6, 1.0]
  pose: [2.926, 4.811, 0.0]
- size: [1.5, 0.6, 1.0]
  pose: [5.818, 4.811, 0.0]
