;; The UFactory xArm 6 without a gripper (PyBullet's xarm/xarm6_robot.urdf): a flange.
(robot-description
  (base fixed)
  (arm arm (base link_base) (tool link6)
       (approach z) (up x)
       (grasps top front side back left right))
  (park (joint1 0.0) (joint2 -0.5) (joint3 -0.6) (joint4 0.0) (joint5 1.1) (joint6 0.0)))
