# kbsearch scenario generate --objects 40 --seed 304 --aoi 24,18 --layout warehouse --shapes ../search/search-shapes.ttl --name warehouse04
name: warehouse04
seed: 1645763816
aoi: [24.0, 18.0]
robot: [0.949, 7.014, 0.0]
target: TargetBox
objects:
- shape: TargetBox
  pose: [5.831, 16.798, -0.218]
- shape: CyanPost
  pose: [16.679, 0.935, 0.066]
- shape: StepL
  pose: [1.233, 10.254, 1.767]
- shape: CyanPost
  pose: [11.381, 0.729, 3.114]
- shape: StepL
  pose: [18.381, 15.367, 3.12]
- shape: BoxTwinLeft
  pose: [10.686, 16.864, 1.778]
- shape: BoxTwinBack
  pose: [15.401, 16.193, 4.704]
- shape: TwinBlueFront
  pose: [14.671, 17.543, 4.617]
- shape: StepL
  pose: [19.15, 0.826, 0.253]
- shape: LanternTwinLeft
  pose: [3.504, 6.297, 0.238]
- shape: LongCrate
  pose: [0.648, 5.04, -0.217]
- shape: BoxTwinLeft
  pose: [10.936, 3.77, 4.438]
- shape: Lantern
  pose: [8.39, 15.954, 1.688]
- shape: LanternTwinLeft
  pose: [15.63, 12.492, 3.055]
- shape: CyanPost
  pose: [10.069, 9.265, 0.253]
- shape: TwinOrange
  pose: [2.811, 12.479, 4.982]
- shape: TwinBlueFront
  pose: [0.809, 14.238, 1.627]
- shape: StepL
  pose: [20.57, 15.741, 0.17]
- shape: BoxTwinLeft
  pose: [19.801, 12.085, -0.186]
- shape: BoxTwinBack
  pose: [1.836, 14.992, 0.053]
- shape: BoxTwinLeft
  pose: [23.495, 9.03, 2.941]
- shape: Lantern
  pose: [23.325, 1.469, 4.705]
- shape: TallPillar
  pose: [6.369, 9.268, 3.267]
- shape: Lantern
  pose: [2.644, 3.272, -0.049]
- shape: Lantern
  pose: [12.08, 17.033, -0.001]
- shape: CyanPost
  pose: [0.883, 15.933, 3.07]
- shape: BoxTwinLeft
  pose: [13.2, 16.802, 1.396]
- shape: Lantern
  pose: [0.511, 17.196, 1.62]
- shape: BoxTwinBack
  pose: [16.697, 15.593, 0.163]
- shape: RedPost
  pose: [13.778, 11.977, 2.932]
- shape: TwinOrange
  pose: [15.955, 9.406, 4.663]
- shape: BoxTwinLeft
  pose: [17.49, 6.398, 3.406]
- shape: BoxTwinBack
  pose: [3.679, 16.765, 2.875]
- shape: LanternTwinLeft
  pose: [17.455, 9.597, 1.519]
- shape: TallPillar
  pose: [6.553, 6.154, 1.679]
- shape: LanternTwinBack
  pose: [13.742, 3.798, -0.045]
- shape: TwinBlueFront
  pose: [0.464, 1.062, 3.176]
- shape: BoxTwinLeft
  pose: [5.156, 17.592, -0.287]
- shape: LongCrate
  pose: [15.802, 0.528, 2.869]
- shape: TwinOrange
  pose: [14.167, 6.053, 3.178]
obstacles:
- size: [6.37, 1.2, 1.0]
  pose: [5.362, 2.16, 0.0]
- size: [4.02, 1.2, 1.0]
  pose: [12.021, 2.16, 0.0]
- size: [7.11, 1.2, 1.0]
  pose: [19.12, 2.16, 0.0]
- size: [6.37, 1.2, 1.0]
  pose: [5.362, 4.964, 0.0]
- size: [4.02, 1.2, 1.0]
  pose: [12.021, 4.964, 0.0]
- size: [7.11, 1.2, 1.0]
  pose: [19.12, 4.964, 0.0]
- size: [6.37, 1.2, 1.0]
  pose: [5.362, 7.971, 0.0]
- size: [4.02, 1.2, 1.0]
  pose: [12.021, 7.971, 0.0]
- size: [7.11, 1.2, 1.0]
  pose: [19.12, 7.971, 0.0]
- size: [6.37, 1.2, 1.0]
  pose: [5.362, 10.803, 0.0]
- size: [4.02, 1.2, 1.0]
  pose: [12.021, 10.803, 0.0]
- size: [7.11, 1.2, 1.0]
  pose: [19.12, 10.803, 0.0]
- size: [6.37, 1.2, 1.0]
  pose: [5.362, 13.883, 0.0]
- size: [4.02, 1.2, 1.0]
  pose: [12.021, 13.883, 0.0]
- size: [7.11, 1.2, 1.0]
  pose: [19.12, 13.883, 0.0]
shapes: [../search/search-shapes.ttl]
