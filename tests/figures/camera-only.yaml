# A pipeline without localization or maps: its snapshots are the camera image and the top view.
scenario: ../../configs/scenarios/fig2.yaml
providers:
  CameraMatrix: CameraMatrixProvider
