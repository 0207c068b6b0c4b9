# kbsearch scenario generate --objects 14 --seed 224 --aoi 18,12 --layout dead-ends --name search24
name: search24
seed: 1719236978
aoi: [18.0, 12.0]
robot: [0.674, 8.138, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [12.423, 4.515, 4.8]
- shape: RedPost
  pose: [16.176, 11.498, 4.872]
- shape: TallPillar
  pose: [17.182, 7.416, 4.548]
- shape: TwinBlueFront
  pose: [2.378, 1.281, 4.88]
- shape: TwinOrange
  pose: [0.443, 2.579, 0.109]
- shape: TallPillar
  pose: [7.717, 10.661, 1.811]
- shape: StepL
  pose: [4.548, 8.452, 3.334]
- shape: TwinBlueFront
  pose: [14.746, 0.538, 1.483]
- shape: TwinOrange
  pose: [9.994, 3.46, 1.693]
- shape: GreenCube
  pose: [7.408, 4.634, 3.133]
- shape: StepL
  pose: [4.38, 10.614, 4.849]
- shape: TwinOrange
  pose: [6.537, 10.378, 3.167]
- shape: TwinBlueFront
  pose: [17.074, 9.002, 2.97]
- shape: TallPillar
  pose: [1.759, 3.866, 4.905]
obstacles:
- size: [8.03, 0.6, 1.0]
  pose: [5.642, 6.369, 0.0]
- size: [6.51, 0.6, 1.0]
  pose: [13.946, 6.369, 0.0]
- size: [0.3, 4.88, 1.0]
  pose: [3.114, 3.619, 0.0]
- size: [0.3, 3.97, 1.0]
  pose: [3.114, 8.663, 0.0]
- size: [0.3, 6.05, 1.0]
  pose: [5.741, 3.034, 0.0]
- size: [0.3, 3.98, 1.0]
  pose: [5.741, 8.666, 0.0]
- size: [0.3, 6.05, 1.0]
  pose: [8.356, 3.034, 0.0]
- size: [0.3, 4.18, 1.0]
  pose: [8.356, 8.77, 0.0]
- size: [0.3, 4.89, 1.0]
  pose: [10.618, 3.613, 0.0]
- size: [0.3, 4.07, 1.0]
  pose: [10.618, 8.715, 0.0]
- size: [0.3, 4.99, 1.0]
  pose: [13.096, 3.565, 0.0]
- size: [0.3, 3.95, 1.0]
  pose: [13.096, 8.652, 0.0]
- size: [0.3, 6.05, 1.0]
  pose: [16.107, 3.034, 0.0]
- size: [0.3, 4.3, 1.0]
  pose: [16.107, 8.829, 0.0]
