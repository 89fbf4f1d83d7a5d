# DD2010 with a real robot's error sources (docs/scenarios.md "Error sources"). The kinematics,
# camera and noise are robots/dd2010.yaml's, unchanged; the errors: section at the end is what
# this file adds. Values marked FITTED were chosen while looking at Table I's sector column
# (docs/experiments.md, fitted values); the others come from the source given or are assumptions.
# DD2010 (Darmstadt Dribblers, based on the HR30 by the Hajime research institute): the paper's
# robot. 21 DOF, Robotis Dynamixel servos (18 x RX-28, 3 x RX-64), FitPC2 (Atom Z530 1.6 GHz).
# The paper gives no kinematic or camera numbers; every value below it does not state is an
# assumption for a ~0.6 m KidSize robot of 2010 and says so.
# Robot frame: origin on the ground between the feet, x forward, y left, z up. SI units.
name: DD2010-calibrated
body:
  height: 0.6          # assumption: ~0.6 m tall KidSize robot, top of the head
  radius: 0.12         # assumption: the cylinder others see (shoulder half-width)
head:
  neckOffset: [0.0, 0.0, 0.50]    # assumption: pan/tilt axes 0.5 m above the ground
  cameraOffset: [0.03, 0.0, 0.05] # assumption: camera 3 cm ahead of, 5 cm above the tilt axis
  cameraPitch: 0.0                # camera looks along the head's x axis
  panMin: -2.356194490192345      # REFERENCE: pan +-135 deg
  panMax: 2.356194490192345
  tiltMin: -0.5236                # assumption: -30 deg (up); positive tilt looks down
  tiltMax: 1.2217                 # assumption: 70 deg down, the torso blocks more
  maxSpeed: 6.0                   # REFERENCE: teams limit RX-28 look motions to ~6 rad/s ...
  maxAcceleration: 14.0           # ... and ~14 rad/s^2
walk:
  maxForwardSpeed: 0.25           # assumption: m/s
  maxBackwardSpeed: 0.1           # assumption
  maxSidewaysSpeed: 0.1           # assumption
  maxTurnSpeed: 1.0               # assumption: rad/s
  maxAcceleration: 0.4            # assumption: m/s^2 per axis
  maxAngularAcceleration: 2.0     # assumption: rad/s^2
  swayRollAmplitude: 0.06         # assumption: ~3.5 deg lateral sway over each stance foot
  swayPitchAmplitude: 0.02        # assumption: ~1 deg forward/back rocking per step
  stepFrequency: 1.4              # assumption: gait cycles per second (2.8 steps/s)
camera:
  width: 640                      # assumption: a VGA USB camera, the usual choice in 2010
  height: 480
  horizontalFov: 1.1345           # assumption: 65 deg
  pixelNoise: 4.0                 # assumption: intensity levels (0-255), an indoor webcam
  exposureTime: 0.01              # assumption: s, 10 ms under hall lighting
noise:
  jointAngle: 0.005               # assumption: rad, ~ the RX-28's 0.29 deg resolution
  imuAngle: 0.01                  # assumption: rad, torso roll/pitch from the accelerometer
  gyro: 0.02                      # assumption: rad/s
  acc: 0.1                        # assumption: m/s^2
  odometryTranslation: 0.1        # assumption: 10 % of the distance walked (1 sigma)
  odometryRotation: 0.1           # assumption: 10 % of the angle turned
  odometryRotationPerMetre: 0.05  # assumption: rad of heading error per m walked
angularUncertainty:               # REFERENCE "Camera projection and uncertainty"
  standingTilt: 0.02
  standingPan: 0.04
  walkingTilt: 0.04
  walkingPan: 0.04
errors:
  # Image against joints: the time from the end of a frame's readout (its last row; the rows
  # before it are older by the rolling shutter below) to the cycle that reads the joint angles and
  # IMU with it: USB transfer of a VGA frame and the driver's queue. Assumption: 10 ms, jitter
  # 5 ms (USB scheduling; latency + jitter as e.g. the Rock robotics framework's timestamping
  # documentation separates them), so the image's middle row is 25 ms old, about one frame
  # period. FITTED in part: first 33 ms from the end of readout (the middle row 48 ms old), which
  # lost the SelfLocator under active gaze in Table II (docs/experiments.md, fitted values).
  imageLatency: 0.010
  imageJitter: 0.005
  # Gear play of the RX-28 head servos: Robotis gives 20 arcmin (0.33 deg) for the MX-28, which
  # shares the RX-28's 193:1 gear train; the RX-28's page gives none. Assumption: 0.5 deg for
  # worn competition servos.
  headBacklash: [0.0087, 0.0087]
  # Camera calibration error fixed for a run: what remains after a manual calibration of the
  # camera's mounting, drawn per run (seed). Assumption: 0.5 deg in each axis, a few tenths of a
  # degree as a careful manual calibration leaves. FITTED (Table I's sector column at 1 m, with
  # the grid's false positives gone; docs/experiments.md): 0.2 deg before, when 0.5 deg made the
  # SelfLocator's position RMSE on Table I's scene 1.1 m; on the line-localizing SelfLocator it is
  # 0.05 m.
  calibrationSigma: [0.0087, 0.0087, 0.0087]
  # IMU: attitude from a filtered accelerometer and rate gyros over the RS232 link. Assumption:
  # 15 ms latency; drift 0.001 rad/sqrt(s) (a few tenths of a degree over a minute).
  imuLatency: 0.015
  imuDrift: 0.001
  # Walking shocks at foot contact (head and neck compliance, the camera's mount), roll and pitch
  # 1 sigma: FITTED (Table I's sector column, with borderRobotRate), 0.6 and 1.7 deg.
  shock: [0.01, 0.03]
  shockDecay: 0.05
  # Frames lost on the USB link. Assumption: 2 %.
  droppedFrames: 0.02
  # Small dark blobs on the carpet (shadows, cables, a referee's shoe): off. Tried while fitting
  # (0.02-0.3 per frame): each raised the sector's 2 m figure above the 1 and 3 m ones, and the
  # grid's above the sector's (docs/experiments.md).
  blobRate: 0.0
  # Partial robots at the image border (robots and people beside the view), one frame each:
  # FITTED (Table I's sector column), one frame in 100.
  borderRobotRate: 0.01
  borderRobotRange: [0.5, 3.0]
  # Rolling shutter: a CMOS webcam reads its rows out over up to one frame period at its highest
  # frame rate (e.g. XIMEA's manual: the row delay adds up to 1/fps). Assumption: 30 ms at 30 Hz.
  rollingShutter: 0.03
