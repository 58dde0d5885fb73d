;; The Franka Emika Panda with its hand (PyBullet's franka_panda/panda.urdf, robot name `panda`).
;; A fixed arm: it works from where it stands. No camera of its own: a plan gives one on a
;; tripod with (camera (pose ...)).
(robot-description
  (base fixed)
  (arm arm (base panda_link0) (tool panda_grasptarget)
       ;; The hand points along its +z; the fingers slide along its y.
       (approach z) (up x)
       (gripper (panda_finger_joint1 0.04 0.0))
       (grasps top front side back left right))
  ;; Franka's "ready" pose: the hand above the base, pointing down.
  (park (panda_joint1 0.0) (panda_joint2 -0.785) (panda_joint3 0.0) (panda_joint4 -2.356)
        (panda_joint5 0.0) (panda_joint6 1.571) (panda_joint7 0.785)
        (panda_finger_joint1 0.04)))
