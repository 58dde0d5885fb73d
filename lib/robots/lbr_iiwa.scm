;; The KUKA LBR iiwa 14 (PyBullet's kuka_iiwa/model.urdf, robot name `lbr_iiwa`): a flange, no
;; gripper. The tool centre point is the flange face, 0.045 m out along link 7's +z.
(robot-description
  (base fixed)
  (arm arm (base lbr_iiwa_link_0) (tool lbr_iiwa_link_7 ((0 0 0.045) (0 0 0 1)))
       (approach z) (up x)
       (grasps top front side back left right))
  (park (lbr_iiwa_joint_1 0.0) (lbr_iiwa_joint_2 0.5) (lbr_iiwa_joint_3 0.0) (lbr_iiwa_joint_4 -1.5)
        (lbr_iiwa_joint_5 0.0) (lbr_iiwa_joint_6 1.0) (lbr_iiwa_joint_7 0.0)))
