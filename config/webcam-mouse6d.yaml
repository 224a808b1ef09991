# A 6-DOF mouse on a real USB camera (see docs/live-camera.md). Run:
#   vg-tracker --config config/webcam-mouse6d.yaml
mode: mouse6d
source: v4l2:/dev/video0
camera: camera.yaml          # from vg-calibrate; without it: fov (degrees)
# fov: 37
width: 640
height: 480
fps: 60
pixel_format: yuyv           # grey | yuyv | mjpeg; default: the first the camera offers
exposure: 50                 # 100 us units: short, so only the LEDs remain bright
gain: 0
threshold: 100               # detector threshold, 0..255
device_id: mouse6d
record: run.jsonl
