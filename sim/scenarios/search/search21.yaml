# kbsearch scenario generate --objects 11 --seed 221 --aoi 18,12 --layout dead-ends --name search21
name: search21
seed: 310156726
aoi: [18.0, 12.0]
robot: [0.532, 2.017, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [17.143, 9.254, 4.468]
- shape: TwinBlueFront
  pose: [1.767, 0.606, 4.556]
- shape: RedPost
  pose: [2.206, 4.602, 4.472]
- shape: TwinOrange
  pose: [4.667, 4.653, 0.135]
- shape: TwinOrange
  pose: [6.605, 10.765, 1.388]
- shape: TwinBlueFront
  pose: [10.364, 9.417, 4.609]
- shape: TallPillar
  pose: [9.619, 8.502, 4.461]
- shape: StepL
  pose: [11.159, 11.261, 5.001]
- shape: TwinOrange
  pose: [4.628, 9.357, 1.846]
- shape: RedPost
  pose: [15.176, 4.781, -0.153]
- shape: RedPost
  pose: [6.838, 2.71, 1.495]
obstacles:
- size: [4.76, 0.6, 1.0]
  pose: [4.025, 6.589, 0.0]
- size: [9.88, 0.6, 1.0]
  pose: [12.262, 6.589, 0.0]
- size: [0.3, 5.15, 1.0]
  pose: [2.846, 3.705, 0.0]
- size: [0.3, 5.09, 1.0]
  pose: [2.846, 9.444, 0.0]
- size: [0.3, 5.13, 1.0]
  pose: [5.837, 3.713, 0.0]
- size: [0.3, 5.09, 1.0]
  pose: [5.837, 9.444, 0.0]
- size: [0.3, 5.14, 1.0]
  pose: [8.468, 3.709, 0.0]
- size: [0.3, 3.78, 1.0]
  pose: [8.468, 8.79, 0.0]
- size: [0.3, 5.22, 1.0]
  pose: [11.448, 3.671, 0.0]
- size: [0.3, 3.74, 1.0]
  pose: [11.448, 8.769, 0.0]
- size: [0.3, 5.27, 1.0]
  pose: [14.222, 3.645, 0.0]
- size: [0.3, 3.76, 1.0]
  pose: [14.222, 8.777, 0.0]
