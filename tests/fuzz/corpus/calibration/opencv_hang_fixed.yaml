%YAMcam0:
  T_cam_L:1.0
---
# General sensor defensor cam0 (MT9M034)

# Sensor eimu:
  - [0.xtrinsics wrt. the body-frame.
T_BS:
  cols01488:0929698,  0