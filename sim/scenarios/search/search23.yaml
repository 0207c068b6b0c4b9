# kbsearch scenario generate --objects 13 --seed 223 --aoi 18,12 --layout corridor --name search23
name: search23
seed: 732904336
aoi: [18.0, 12.0]
robot: [0.705, 7.929, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [7.812, 2.501, 4.967]
- shape: GreenCube
  pose: [17.241, 3.22, 4.459]
- shape: TwinBlueFront
  pose: [0.703, 1.552, 4.728]
- shape: GreenCube
  pose: [1.482, 3.314, -0.096]
- shape: LongCrate
  pose: [14.804, 8.396, 0.132]
- shape: GreenCube
  pose: [11.219, 7.992, 0.207]
- shape: RedPost
  pose: [7.771, 7.347, 1.326]
- shape: TwinOrange
  pose: [17.563, 10.885, -0.027]
- shape: StepL
  pose: [12.237, 8.383, 4.564]
- shape: TwinOrange
  pose: [5.321, 3.538, 3.405]
- shape: TwinBlueFront
  pose: [10.252, 10.454, 4.967]
- shape: StepL
  pose: [13.817, 7.816, 1.554]
- shape: LongCrate
  pose: [0.782, 11.042, -0.297]
obstacles:
- size: [4.99, 0.6, 1.0]
  pose: [4.137, 4.559, 0.0]
- size: [2.8, 0.6, 1.0]
  pose: [9.245, 4.559, 0.0]
- size: [5.55, 0.6, 1.0]
  pose: [14.328, 4.559, 0.0]
- size: [13.05, 0.6, 1.0]
  pose: [8.17, 6.538, 0.0]
- size: [1.29, 0.6, 1.0]
  pose: [16.454, 6.538, 0.0]
- size: [1.91, 0.6, 1.0]
  pose: [2.855, 9.419, 0.0]
- size: [8.19, 0.6, 1.0]
  pose: [9.046, 9.419, 0.0]
- size: [2.78, 0.6, 1.0]
  pose: [15.61, 9.419, 0.0]
