;; The UFactory xArm 6 with its gripper (PyBullet's xarm/xarm6_with_gripper.urdf). The gripper
;; has no fingertip frame: the tool centre point is 0.172 m out along its +z (UFactory's
;; figure; the closed pads end 0.1745 m out). Its drive joint is 0 open, 0.85 closed.
(robot-description
  (base fixed)
  (arm arm (base link_base) (tool xarm_gripper_base_link ((0 0 0.172) (0 0 0 1)))
       (approach z) (up x)
       (gripper (drive_joint 0.0 0.85))
       (grasps top front side back left right))
  (park (joint1 0.0) (joint2 -0.5) (joint3 -0.6) (joint4 0.0) (joint5 1.1) (joint6 0.0)
        (drive_joint 0.0)))
