;; Robot descriptions: what spatula knows of a robot beyond its URDF. The shipped ones, the
;; suggested ones, setting one, what is refused (and that a refusal changes nothing), a fixed
;; arm with a camera on a tripod, two robots in one world, and a URDF kitchen's surfaces.

(define pb "../shared/data/pybullet_data/")
(define (urdf file) (string-append pb file))
(define k (kitchen-world))
(define before (world-snapshot k))

;; ---------------------------------------------------------------------------
;; The PR2's shipped description, read back and set again.

(define pr2 (robot-description k 'pr2))
(test "the PR2's description has its parts in order" (map car (cdr pr2))
  '(base arm arm camera torso head park))
(test "its camera" (assoc 'camera (cdr pr2))
  '(camera (link wide_stereo_optical_frame) (convention optical)))
(test "its head" (assoc 'head (cdr pr2)) '(head head_pan_joint head_tilt_joint))
(test "a description set as printed gives the same description"
  (robot-description (set-robot-description k 'pr2 pr2) 'pr2) pr2)
(test "the suggestion finds the PR2's arms, torso and head from the URDF alone"
  (map (lambda (c) (if (equal? (car c) 'arm) (list 'arm (cadr c) (assoc 'tool (cddr c)) (assoc 'approach (cddr c))) c))
       (filter (lambda (c) (member (car c) '(base arm torso head))) (cdr (suggest-robot-description k 'pr2))))
  '((base mobile)
    (arm left (tool l_gripper_tool_frame) (approach x))
    (arm right (tool r_gripper_tool_frame) (approach x))
    (torso torso_lift_joint)
    (head head_pan_joint head_tilt_joint)))

;; ---------------------------------------------------------------------------
;; What is refused, with the closest names; the world is unchanged.

(test-error "a description naming an unknown link lists the closest names"
  (set-robot-description k 'pr2 '((arm right (base torso_lift_link) (tool r_gripper_tool_fram))))
  "arm `right`: (tool ...): no link `r_gripper_tool_fram`; did you mean r_gripper_tool_frame, l_gripper_tool_frame?")
(test-error "a tool frame not below the arm's base"
  (set-robot-description k 'pr2 '((arm right (base r_gripper_tool_frame) (tool torso_lift_link))))
  "the tool frame `torso_lift_link` is not below the base `r_gripper_tool_frame`")
(test-error "gripper values outside the joint's limits"
  (set-robot-description k 'pr2
    '((arm right (base torso_lift_link) (tool r_gripper_tool_frame) (gripper (r_gripper_l_finger_joint 0.9 0.0)))))
  "(gripper ...): open: joint `r_gripper_l_finger_joint` value 0.9 is outside its limits [0, 0.548]")
(test-error "an external camera with a bad pose"
  (set-robot-description k 'pr2 '((camera (pose ((0 0 +nan.0) (0 0 0 1))))))
  "(camera (pose ...))")
(test-error "an external camera with a zero quaternion"
  (set-robot-description k 'pr2 '((camera (pose ((1 0 1) (0 0 0 0))))))
  "a rotation needs a non-zero quaternion")
(test-error "a camera with both a link and a pose"
  (set-robot-description k 'pr2 '((camera (link wide_stereo_optical_frame) (pose ((1 0 1) (0 0 0 1))))))
  "has both (link ...) and (pose ...)")
(test-error "parallel approach and up axes"
  (set-robot-description k 'pr2 '((arm right (base torso_lift_link) (tool r_gripper_tool_frame) (approach x) (up -x))))
  "are parallel")
(test-error "an unknown grasp"
  (set-robot-description k 'pr2 '((arm right (base torso_lift_link) (tool r_gripper_tool_frame) (grasps side diagonal))))
  "unknown grasp `diagonal`; known: side, top, front, back, left, right")
(test-error "an unknown clause"
  (set-robot-description k 'pr2 '((wheels 4)))
  "unknown clause (wheels ...)")
(test-error "a head joint that is an arm's"
  (set-robot-description k 'pr2 '((arm right (base torso_lift_link) (tool r_gripper_tool_frame)) (head r_wrist_roll_joint)))
  "joint `r_wrist_roll_joint` is in arm `right` and also a torso or head joint")
(test-error "park values are checked too"
  (set-robot-description k 'pr2 '((park (torso_lift_joint 2.0))))
  "value 2 is outside its limits [0, 0.33]")
(test-error "a description for another robot does not fit"
  (set-robot-description k 'pr2 '((arm arm (base panda_link0) (tool panda_grasptarget))))
  "the description of robot `pr2` (URDF `spatula-pr2`): arm `arm`: (base ...): no link `panda_link0`")
(test "refused descriptions changed nothing" (world-snapshot k) before)

;; ---------------------------------------------------------------------------
;; A Panda on PyBullet's table, its camera on a tripod.

(define t0 (assert-urdf (make-world) 'table (urdf "table/table.urdf") (make-pose 0 0 0)))
(define t1 (park (assert-urdf t0 'panda (urdf "franka_panda/panda.urdf") (make-pose -0.6 0 0.625)) 'panda))
(define t2 (assert-urdf t1 'lego (urdf "lego/lego.urdf") (make-pose -0.2 0.1 0.6411)))
(test "the Panda's shipped description: a fixed arm, its hand's +z the approach"
  (filter (lambda (c) (member (car c) '(base arm))) (cdr (robot-description t2 'panda)))
  '((base fixed)
    (arm arm (base panda_link0) (tool panda_grasptarget) (approach z) (up x)
         (gripper (panda_finger_joint1 0.04 0.0)) (grasps top front side back left right))))
(test "the suggestion finds the same hand from the URDF alone"
  (assoc 'arm (cdr (suggest-robot-description t2 'panda)))
  '(arm arm (base panda_link0) (tool panda_grasptarget) (approach z) (up x)
        (gripper (panda_finger_joint1 0.04 0.0)) (grasps side top)))
(test "a lego brick read from a URDF is an object physics moves" (list (robot? t2 'lego) (stable? t2 'lego)) '(#f #t))
(test "the Panda reaches the brick on the table" (reachable? t2 'panda 'lego) #t)
(test "from above: its first grasp is top" (cadr (grasp-of t2 'panda 'lego)) 'top)
(test "closing the gripper" (cdr (assoc 'panda_finger_joint1 (joint-state (set-gripper t2 'panda 'arm 'closed) 'panda))) 0.0)
(test-error "the Panda has no camera until one is described" (robot-camera t2 'panda) "has no camera")
(define tripod-pose (camera-pose (camera-looking-at (make-camera (make-pose 0.9 -0.1 1.3)) t2 'lego)))
(define t3 (set-robot-description t2 'panda
             `(robot-description
                ,@(cdr (robot-description t2 'panda))
                (camera (pose ,tripod-pose) (fov 1.2) (width 320) (height 240)))))
(test "the tripod camera is where the description puts it, with its lens"
  (list (camera-pose (robot-camera t3 'panda))
        (cadr (assoc 'width (camera-intrinsics (robot-camera t3 'panda)))))
  (list tripod-pose 320))
(test "a camera on a tripod does not turn" (robot-can-look? t3 'panda) #f)
(test "turned-to leaves such a robot as it is" (world-snapshot (turned-to t3 'panda 'lego)) (world-snapshot t3))
(test-error "look-at has nothing to turn" (look-at t3 'panda 'lego) "sees through a camera in the world")
(test-error "robot-camera-link of an external camera" (robot-camera-link t3 'panda) "not a link")
(test-error "a fixed robot has no place to stand"
  (reference (a location ((to reach) (object lego) (robot panda))) t3)
  "`panda` has a fixed base: it works from where it is")
(set-current-world! t3)
(test "looking at something in view is checked, not turned to"
  (world-snapshot (car (top-level (perform (an action ((type looking-at) (target lego) (robot panda)))))))
  (world-snapshot t3))
(set-current-world! (assert-pose t3 'lego (make-pose 0.5 -0.45 0.6411)))
(test-error "what the tripod camera does not see fails the looking-at"
  (top-level (perform (an action ((type looking-at) (target lego) (robot panda)))))
  "object-not-visible: lego is not visible from panda's camera, which cannot turn")
(test-error "a fixed robot does not navigate"
  (top-level (perform (an action ((type navigating) (location ,(make-pose 0 0 0.625)) (robot panda)))))
  "navigation-failure: panda has a fixed base: it cannot navigate")
(set-current-world! k)

;; ---------------------------------------------------------------------------
;; Two robots in one world keep their own descriptions.

(define both (assert-urdf t3 'pr2 'spatula-pr2 (make-pose -0.4 -1.2 0 1.5708)))
(test "each robot keeps its own arms" (list (robot-arms both 'pr2) (robot-arms both 'panda)) '((left right) (arm)))
(test "each its own base" (map (lambda (r) (cadr (assoc 'base (cdr (robot-description both r))))) '(pr2 panda))
  '(mobile fixed))
(test "a designator names its robot"
  (pose? (reference (a location ((on table) (for lego) (in-reach lego) (robot panda))) both)) #t)

;; ---------------------------------------------------------------------------
;; A URDF kitchen's surfaces: (on kitchen) is the counter near the robot, at its height.

(define pc "../shared/data/pycram/resources/")
(define kw0 (assert-urdf (make-world) 'kitchen (string-append pc "worlds/kitchen.urdf") (make-pose 0 0 0)))
(define kw1 (park (assert-urdf kw0 'pr2 (string-append pc "robots/pr2.urdf") (make-pose 0.75 1 0)) 'pr2))
(define kw (assert-object kw1 'box 'milk (make-pose 1.3 1 0.9)))
(define counter-place (reference (a location ((on kitchen) (for milk) (in-reach milk))) kw))
(test "a place on the counter within reach, at the counter's height"
  (list (< 0.84 (caddr (car counter-place)) 0.87) (reachable? (assert-pose kw 'milk counter-place) 'pr2 'milk))
  '(#t #t))
(test "the milk put there stands on the kitchen, and on one of its links"
  (let ((placed (assert-pose kw 'milk counter-place)))
    (list (stands-on? placed 'milk 'kitchen)
          (pair? (filter (lambda (l) (stands-on? placed 'milk l)) (link-names placed 'kitchen)))))
  '(#t #t))
(test "an object designator on the kitchen finds it"
  (reference (an object ((type box) (on kitchen))) (assert-pose kw 'milk counter-place)) 'milk)
;; The real kitchen and PR2: every place a (to reach) location finds for the milk is one
;; navigating accepts (the same collision test), and no such place has the robot in a
;; counter.
(define (navigates-to-all? w d n)
  (or (= n 0)
      (let ((p (reference d w)))
        (and (with-handler (lambda (e) (displayln "  " (error-object-message e)) #f)
               (top-level
                 (set-current-world! w)
                 (perform (an action ((type navigating) (location ,p)))))
               #t)
             (navigates-to-all? w (next-solution d w) (- n 1))))))
(test "on the real kitchen, every place to reach the milk is one navigating accepts"
  (navigates-to-all? kw (a location ((to reach) (object milk))) 3) #t)
;; The real PR2 at its zero joint state sweeps its arms through the counter; park-arms folds
;; them with its description's park posture.
(define zero-pr2 (assert-urdf kw0 'pr2 (string-append pc "robots/pr2.urdf") (make-pose 0.75 1 0)))
(test "at zero joint state the real PR2's arms are in the kitchen" (pair? (collisions zero-pr2 'pr2)) #t)
(test "park-arms clears them"
  (collisions (car (top-level (set-current-world! zero-pr2) (perform (an action ((type park-arms))))))
              'pr2)
  '())
(test-error "a robot without a torso cannot move one"
  (top-level (set-current-world! t1)
             (perform (an action ((type moving-torso) (robot panda) (position high)))))
  "perform: moving-torso: panda has no torso joint; its description names none (torso joint)")
(test "a place to reach the milk touches nothing but what the robot stands on"
  (collisions (assert-pose kw 'pr2 (reference (a location ((to reach) (object milk))) kw)) 'pr2) '())
