# kbsearch scenario generate --objects 12 --seed 218 --aoi 14,10 --layout dead-ends --name search18
name: search18
seed: 725179853
aoi: [14.0, 10.0]
robot: [0.837, 4.255, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [5.281, 3.637, 2.876]
- shape: RedPost
  pose: [5.774, 0.501, 4.475]
- shape: TallPillar
  pose: [4.229, 8.016, 0.256]
- shape: LongCrate
  pose: [7.691, 4.217, 3.112]
- shape: StepL
  pose: [0.967, 0.914, 1.795]
- shape: TallPillar
  pose: [10.199, 8.092, 3.258]
- shape: StepL
  pose: [11.735, 3.212, -0.277]
- shape: TwinBlueFront
  pose: [10.134, 4.371, 2.971]
- shape: TallPillar
  pose: [1.049, 8.313, 2.975]
- shape: RedPost
  pose: [7.984, 9.562, 2.904]
- shape: GreenCube
  pose: [13.504, 6.359, 0.059]
- shape: LongCrate
  pose: [0.837, 2.699, 3.117]
obstacles:
- size: [2.37, 0.6, 1.0]
  pose: [2.989, 5.439, 0.0]
- size: [7.93, 0.6, 1.0]
  pose: [9.233, 5.439, 0.0]
- size: [0.3, 3.82, 1.0]
  pose: [3.005, 3.219, 0.0]
- size: [0.3, 3.05, 1.0]
  pose: [3.005, 7.274, 0.0]
- size: [0.3, 3.98, 1.0]
  pose: [6.177, 3.138, 0.0]
- size: [0.3, 3.2, 1.0]
  pose: [6.177, 7.351, 0.0]
- size: [0.3, 3.88, 1.0]
  pose: [9.316, 3.187, 0.0]
- size: [0.3, 4.24, 1.0]
  pose: [9.316, 7.869, 0.0]
- size: [0.3, 3.99, 1.0]
  pose: [12.507, 3.133, 0.0]
- size: [0.3, 4.24, 1.0]
  pose: [12.507, 7.869, 0.0]
