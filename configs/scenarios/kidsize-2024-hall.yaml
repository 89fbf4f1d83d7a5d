# The current rules' field in a sports hall: daylight through windows in the left wall (a
# gradient across the field, sunlit patches, shadows that turn slowly), a warm hall light the
# camera's white balance is not set for (robots/modern-kidsize.yaml), vignetting, and white walls
# with white doors (one behind each goal), people, furniture and white objects beyond the carpet.
# Schema: docs/scenarios.md ("Lighting").
description: Two robots and the ball on the 2024 field in a sports hall with daylight
field: ../fields/kidsize-2024.yaml
robot: ../../robots/modern-kidsize.yaml
robots:
  - {name: self, role: striker, team: own, controller: cognition, pose: [-2.0, 0.5, 0.0]}
  - {name: keeper, role: goalie, team: opponent, controller: static, pose: [4.2, 0.2, 3.14159]}
ball:
  position: [0.0, 0.0]
lighting:
  seed: 7
  brightness: 0.9
  ambientShare: 0.55
  gradient: 0.5
  azimuth: 1.9            # light from the left wall, a little from the own goal's end
  elevation: 0.7
  drift: 0.002            # rad/s: the shadows turn 0.12 rad a minute
  clouds: 0.1
  cloudPeriod: 40.0
  patchStrength: 0.35
  shadows: true
  colourTemperature: 4500
  vignetting: 0.3
  hall:
    margin: 2.0
    height: 5.0
  doors:
    - {wall: opponent, position: 0.3, width: 1.0}
    - {wall: own, position: -0.8, width: 1.8}
    - {wall: right, position: 2.5, width: 1.0}
  windows:
    - {wall: left, position: -3.5, width: 1.6}
    - {wall: left, position: 0.0, width: 1.6}
    - {wall: left, position: 3.5, width: 1.6}
  people: 8
  furniture: 5
  whiteObjects: 5
