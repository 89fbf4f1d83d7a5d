# NAO V6 (SoftBank Robotics / Aldebaran), the Standard Platform League's robot, with its top camera.
# Sources: the manufacturer's NAO V6 technical documentation, pages "Technical overview" (height),
# "Video camera" (sensor, field of view, camera positions), "Joints" (head joint ranges) and
# "Links" (segment lengths). Values not from those pages are marked as assumptions.
# Robot frame: origin on the ground between the feet, x forward, y left, z up. SI units.
name: NAOv6
body:
  height: 0.574        # documentation: 574 mm standing
  radius: 0.15         # assumption: half the shoulder width (about 0.28 m) plus the arms
head:
  # documentation (Links): the neck is 126.5 mm above the torso origin, which stands 333 mm above
  # the ground with straight legs (hip offset 85 + thigh 100 + tibia 102.9 + foot height 45.19 mm);
  # assumption: walking and standing with bent knees lower it by about 25 mm.
  neckOffset: [0.0, 0.0, 0.435]
  cameraOffset: [0.05871, 0.0, 0.06364]  # documentation (Video camera): top camera in the head frame
  cameraPitch: 0.0209                   # documentation: the top camera looks 1.2 deg down
  panMin: -2.0857                       # documentation (Joints): HeadYaw +-119.5 deg
  panMax: 2.0857
  tiltMin: -0.6720                      # documentation: HeadPitch -38.5 deg (up) ...
  tiltMax: 0.5149                       # ... to 29.5 deg (down)
  maxSpeed: 6.0                         # assumption: look motions limited as on KidSize robots
  maxAcceleration: 14.0                 # assumption
walk:
  maxForwardSpeed: 0.25           # assumption: a current SPL walk (0.2-0.3 m/s forward)
  maxBackwardSpeed: 0.15          # assumption
  maxSidewaysSpeed: 0.15          # assumption
  maxTurnSpeed: 1.0               # assumption: rad/s
  maxAcceleration: 0.4            # assumption: m/s^2 per axis
  maxAngularAcceleration: 2.0     # assumption: rad/s^2
  swayRollAmplitude: 0.03         # assumption: a low, wide robot sways less than a tall KidSize one
  swayPitchAmplitude: 0.01        # assumption
  stepFrequency: 1.6              # assumption: gait cycles per second
camera:
  width: 640                      # REFERENCE: 640 x 480 at 30 Hz, the resolution teams run
  height: 480                     # (REFERENCE: up to 1280 x 960)
  horizontalFov: 0.9826           # documentation: 56.3 deg horizontal (43.7 deg vertical, 4:3)
  pixelNoise: 3.0                 # assumption: intensity levels (0-255)
  exposureTime: 0.01              # assumption: s
noise:
  jointAngle: 0.002               # assumption: rad; the head joints' magnetic encoders resolve 0.1 deg
  imuAngle: 0.01                  # assumption: rad
  gyro: 0.02                      # assumption: rad/s
  acc: 0.1                        # assumption: m/s^2
  odometryTranslation: 0.1        # assumption: 10 % of the distance walked (1 sigma)
  odometryRotation: 0.1           # assumption
  odometryRotationPerMetre: 0.05  # assumption: rad of heading error per m walked
angularUncertainty:               # assumption: REFERENCE "Camera projection and uncertainty"'s typical sigmas (the paper's robot)
  standingTilt: 0.02
  standingPan: 0.04
  walkingTilt: 0.04
  walkingPan: 0.04
