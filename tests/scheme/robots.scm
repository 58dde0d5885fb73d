;; Robots from Scheme: the default kitchen's pr2, joint states, link poses, arms, IK,
;; reachability, blocking, and their relations.

(define k (kitchen-world))
(define before (world-snapshot k))
(define (round3 x) (/ (round (* x 1000)) 1000))
(define (round-pose p) (list (map round3 (car p)) (map round3 (cadr p))))
;; Numbers in nested lists, each within 1e-6.
(define (close? a b)
  (cond ((and (pair? a) (pair? b)) (and (close? (car a) (car b)) (close? (cdr a) (cdr b))))
        ((and (number? a) (number? b)) (< (abs (- a b)) 1e-6))
        (else (equal? a b))))

(test "the kitchen has a robot" (list (robot? k 'pr2) (robot? k 'cup-1) (robot? k 'nobody)) '(#t #f #f))
(test "its arms" (robot-arms k 'pr2) '(left right))
(test "an arm's chain"
  (arm-info k 'pr2 'right)
  '(right (base torso_lift_link) (tool r_gripper_tool_frame)
    (joints r_shoulder_pan_joint r_shoulder_lift_joint r_upper_arm_roll_joint r_elbow_flex_joint
            r_forearm_roll_joint r_wrist_flex_joint r_wrist_roll_joint)))
(test "links" (length (link-names k 'pr2)) 44)
(test "free joints: torso, head, 2 x 7 arm joints, 2 grippers" (length (joint-names k 'pr2)) 19)
(test "joint limits" (joint-limits k 'pr2 'torso_lift_joint) '(0.0 0.33))
(test "a continuous joint has no limits" (joint-limits k 'pr2 'r_wrist_roll_joint) #f)
(test "the torso frame sits at the PR2's height"
  (round-pose (link-pose k 'pr2 'torso_lift_link)) '((0.5 0.6 0.791) (0.0 0.0 0.0 1.0)))
(test "a link's pose is also (pose w link)"
  (pose k 'torso_lift_link) (link-pose k 'pr2 'torso_lift_link))
(test "the parked right tool frame"
  (map round3 (car (link-pose k 'pr2 'r_gripper_tool_frame))) '(0.889 0.133 0.883))

(define up (set-joint-state k 'pr2 '((torso_lift_joint . 0.2))))
(test "set-joint-state returns a new world"
  (map round3 (car (link-pose up 'pr2 'torso_lift_link))) '(0.5 0.6 0.991))
(test "... and leaves the old one"
  (map round3 (car (link-pose k 'pr2 'torso_lift_link))) '(0.5 0.6 0.791))
(test "joint-state reads it back" (cdr (assoc 'torso_lift_joint (joint-state up 'pr2))) 0.2)
(test "a list pair works as well as a dotted pair"
  (cdr (assoc 'torso_lift_joint (joint-state (set-joint-state k 'pr2 '((torso_lift_joint 0.1))) 'pr2)))
  0.1)

(test "reachable: the cup on the counter" (reachable? k 'pr2 'cup-1) #t)
(test "reachable with one arm" (reachable? k 'pr2 'cup-1 'right) #t)
(test "not reachable: the plate on the table behind the robot" (reachable? k 'pr2 'plate-1) #f)
(test "reachable-arms" (reachable-arms k 'pr2 'mondamin) '(right))
(test "reachable-pose? in front of the robot"
  (reachable-pose? k 'pr2 (make-pose 1.1 0.45 0.95) 'right) #t)
(test "reachable-pose? two metres away"
  (reachable-pose? k 'pr2 (make-pose 3.0 0.45 0.95) 'right) #f)
(test "ik gives the arm's joints"
  (map car (ik k 'pr2 'right (make-pose 1.1 0.45 0.95)))
  '(r_shoulder_pan_joint r_shoulder_lift_joint r_upper_arm_roll_joint r_elbow_flex_joint
    r_forearm_roll_joint r_wrist_flex_joint r_wrist_roll_joint))
(test "ik with the torso moves it too"
  (car (car (ik k 'pr2 'right (make-pose 1.1 0.45 1.2) 'torso #t)))
  'torso_lift_joint)
(test "ik of an unreachable pose" (ik k 'pr2 'right (make-pose 3.0 0.45 0.95)) #f)
(test "the reach report lists every attempt" (length (reach-report k 'pr2 'bowl-1)) 4)

(test "nothing blocks the cup" (blocking k 'pr2 'cup-1) '())
(define walled
  (assert-object k 'box 'wall (make-pose 1.22 0.55 0.9) 'static #t
    'shapes (list (shape-at (box-shape 0.03 0.4 0.3) (make-pose 0 0 0.15)))))
(test "a wall in front of the cup blocks it" (blocking walled 'pr2 'cup-1) '(wall))

;; Relations.
(test "link-poseo: a bound link" (run* (p) (link-poseo k 'pr2 'torso_lift_link p))
  (list (link-pose k 'pr2 'torso_lift_link)))
(test "link-poseo: fresh links enumerate" (length (run* (l p) (link-poseo k 'pr2 l p))) 44)
(test "reachableo: bound" (run* (q) (reachableo k 'pr2 'cup-1)) '(_.0))
(test "reachableo: bound, unreachable" (run* (q) (reachableo k 'pr2 'plate-1)) '())
(test "reachableo: fresh enumerates the reachable objects" (run* (o) (reachableo k 'pr2 o))
  '(mondamin cup-1 spatula-1))
(test "reachable-armo: object bound, arm fresh" (run* (s) (reachable-armo k 'pr2 'cup-1 s)) '(left right))
(test "reachable-armo: both fresh" (length (run* (o s) (reachable-armo k 'pr2 o s))) 5)
(test "reachable-armo: both bound" (run* (q) (reachable-armo k 'pr2 'mondamin 'left)) '())
(test "blockingo: bound object" (run* (b) (blockingo walled 'pr2 'cup-1 b)) '((wall)))
(test "blockingo: checking a list" (run* (q) (blockingo walled 'pr2 'cup-1 '(wall))) '(_.0))
(test "blockingo: which objects does the wall block"
  (run* (o) (blockingo walled 'pr2 o '(wall))) '(mondamin cup-1))

(test-error "reachableo needs a robot" (run 1 (q) (reachableo k q 'cup-1)) "the robot R must be bound")
(test-error "reachableo needs a world" (run 1 (q) (fresh (w) (reachableo w 'pr2 'cup-1))) "W must be bound")
(test-error "link-poseo with a non-robot" (run 1 (q) (link-poseo k 'cup-1 'base_link q)) "cup-1 is not a robot")

;; Bad input.
(test-error "a joint out of its limits" (set-joint-state k 'pr2 '((torso_lift_joint . 0.5)))
  "joint `torso_lift_joint` value 0.5 is outside its limits [0, 0.33]")
(test-error "an unknown joint, with suggestions" (set-joint-state k 'pr2 '((torso_lift_jiont . 0.1)))
  "set-joint-state: robot `pr2` has no movable joint `torso_lift_jiont`; did you mean torso_lift_joint?")
(test-error "an unknown link through object/link names the robot object"
  (pose k 'pr2/no_link) "pose: robot `pr2` has no link `no_link`")
(test-error "an unknown arm of the tool pose names the robot object"
  (tool-pose k 'pr2 'middle) "tool-pose: robot `pr2` has no arm `middle`; arms: left, right")
(test-error "a mimic joint" (set-joint-state k 'pr2 '((r_gripper_r_finger_joint . 0.1)))
  "follows `r_gripper_l_finger_joint`")
(test-error "a NaN joint value" (set-joint-state k 'pr2 '((torso_lift_joint . +nan.0))) "must be a finite number")
(test-error "a malformed joint list" (set-joint-state k 'pr2 '(torso_lift_joint 0.1)) "pairs (joint . value)")
(test-error "an unknown link, with suggestions" (link-pose k 'pr2 'r_gripper_tool_fram)
  "no link `r_gripper_tool_fram`; did you mean r_gripper_tool_frame, l_gripper_tool_frame?")
(test-error "an unknown arm" (ik k 'pr2 'middle (make-pose 1 0 1)) "no arm `middle`; arms: left, right")
(test-error "a NaN IK target" (ik k 'pr2 'right '((+nan.0 0 1) (0 0 0 1))) "coordinate x is NaN")
(test-error "robot functions on a cup" (robot-arms k 'cup-1) "`cup-1` is a `cup`, not a robot")
(test-error "moving a link" (assert-pose k 'base_link (make-pose 0 0 0)) "links move with their joints")
(test-error "a missing URDF" (assert-urdf k 'r2 "no/such/robot.urdf" (make-pose 0 0 0)) "cannot read URDF no/such/robot.urdf")
(test-error "a file that is not XML" (assert-urdf k 'r2 "tests/scheme/robots.scm" (make-pose 0 0 0)) "not well-formed XML")
(test-error "a URDF with two roots" (assert-urdf k 'r2 "tests/data/two-roots.urdf" (make-pose 0 0 0))
  "2 roots (base, stray, at lines 5, 12)")
(test-error "a URDF naming a missing mesh" (assert-urdf k 'r2 "tests/data/missing-mesh.urdf" (make-pose 0 0 0))
  "mesh `package://nowhere/arm.stl` of link `arm` not found; looked in:")
(test "a URDF with a zero mass loads: the link is a massless frame"
  (urdf-warnings (assert-urdf k 'r2 "tests/data/zero-mass.urdf" (make-pose 0 0 0)) 'r2)
  '("links with mass 0, massless frames (as in KDL): `arm` (line 9)"))
(test-error "a URDF with a joint loop" (assert-urdf k 'r2 "tests/data/loop.urdf" (make-pose 0 0 0)) "child of two joints")
(test-error "a URDF link with an empty collision" (assert-urdf k 'r2 "tests/data/no-geometry.urdf" (make-pose 0 0 0))
  "has no geometry")
(test "a URDF with a negative inertia loads with the inertia of its geometry"
  (urdf-warnings (assert-urdf k 'r2 "tests/data/bad-inertia.urdf" (make-pose 0 0 0)) 'r2)
  '("inertias that are not positive, computed from the link's geometry and mass: `arm` (line 9)"))
(test "a catalog object has no URDF warnings" (urdf-warnings k 'cup-1) '())
(test-error "a taken name" (assert-urdf k 'pr2 'spatula-pr2 (make-pose 0 0 0)) "`pr2` is already in the world")

;; Loading URDFs.
(define two (assert-urdf (make-world) 'robby 'spatula-pr2 (make-pose 1 2 0)
              'joints '((torso_lift_joint . 0.1))))
(test "assert-urdf of the shipped robot"
  (close? (car (link-pose two 'robby 'torso_lift_link)) '(0.95 2.0 0.890675)) #t)
(define small (assert-urdf (make-world) 'arm "tests/data/arm.urdf" (make-pose 0 0 0)))
(test "a URDF with a mesh found next to it" (link-names small 'arm) '(base arm tool))
(test "its mesh link collides, named object/link"
  (close? (object-bounds small 'arm/arm) '((0.0 0.0 0.1) (0.2 0.1 0.15))) #t)

(test "nothing changed the kitchen" (equal? before (world-snapshot k)) #t)
