;; Containers in PyCRAM's kitchen (read in place from ../shared): what rides with a drawer,
;; what a closed drawer hides, places inside drawers and the fridge, object knowledge.

(define pc "../shared/data/pycram/resources/")
(define kw0 (assert-urdf (make-world) 'kitchen (string-append pc "worlds/kitchen.urdf") (make-pose 0 0 0)))
(define kw (park (assert-urdf kw0 'pr2 (string-append pc "robots/pr2.urdf") (make-pose 0.3 0.9 0)) 'pr2))
(define drawer 'sink_area_left_upper_drawer_main)
(define drawer-joint 'sink_area_left_upper_drawer_main_joint)
(define (x-of w o) (car (car (pose w o))))

;; ---------------------------------------------------------------------------
;; What spatula finds in the URDF.

(test "the kitchen's containers: its drawers, the fridge, the oven, the dishwasher"
  (list (length (containers kw 'kitchen))
        (length (filter (lambda (c) (equal? (cadr (assoc 'class (cdr c))) 'drawer)) (containers kw 'kitchen))))
  '(16 13))
(test "a drawer opens by its own joint and has its handle"
  (map (lambda (k) (cadr (assoc k (cdr (container-info kw drawer))))) '(class joint opener handle))
  (list 'drawer drawer-joint drawer 'sink_area_left_upper_drawer_handle))
(test "the fridge opens by its door, whose handle it has, closed at 0 and open at 90 degrees"
  (map (lambda (k) (cdr (assoc k (cdr (container-info kw 'iai_fridge_main))))) '(joint opener handle travel))
  '((iai_fridge_door_joint) (iai_fridge_door) (iai_fridge_door_handle) (0.0 1.57079632679)))
(test "the fridge's floors: a shelf and its bottom, each with the room above it"
  (map (lambda (f) (list (< 0.0 (car f) 1.3) (> (cadr f) 0.1)))
       (cdr (assoc 'floors (cdr (container-info kw 'iai_fridge_main)))))
  '((#t #t) (#t #t)))
(test-error "a counter is no container; the error lists the containers"
  (container-info kw 'sink_area)
  "the containers of `kitchen`: sink_area_trash_drawer_main")
(test "a user renames what the drawers are, and they are no containers any more"
  (filter (lambda (c) (equal? (cadr (assoc 'class (cdr c))) 'drawer))
          (containers (define-link-class kw "*_drawer_main" 'handle) 'kitchen))
  '())

;; ---------------------------------------------------------------------------
;; Places inside, and objects riding with the drawer.

(define w1 (assert-object (assert-object kw 'spoon 'spoon-1 (make-pose 0 0 2))
                          'milk 'milk-1 (make-pose 0 2 2)))
(define spoon-place (reference (a location ((in ,drawer) (for spoon-1))) w1))
(define w2 (assert-pose w1 'spoon-1 spoon-place))
(test "a place in the drawer is on its floor, inside its walls, and the spoon stands there"
  (list (< (abs (- (caddr (car spoon-place)) 0.7325)) 0.002)
        (inside? w2 'spoon-1 drawer) (stable? w2 'spoon-1) (contents w2 drawer))
  '(#t #t #t (spoon-1)))
(define (all-clear? d n)
  (or (= n 0)
      (let ((w (assert-pose w1 'spoon-1 (reference d w1))))
        (and (inside? w 'spoon-1 drawer) (null? (collisions w 'spoon-1))
             (all-clear? (next-solution d w1) (- n 1))))))
(test "every place in the drawer keeps the spoon clear of the walls"
  (all-clear? (a location ((in ,drawer) (for spoon-1))) 5) #t)
(define milk-place (reference (a location ((in iai_fridge_main) (for milk-1))) w2))
(define w3 (assert-pose w2 'milk-1 milk-place))
(test "the milk goes in the fridge, on a floor with room for it, and stands"
  (list (inside? w3 'milk-1 'iai_fridge_main) (stable? w3 'milk-1)) '(#t #t))
(test-error "the milk does not fit in a 9 cm drawer: a failure saying why"
  (reference (a location ((in ,drawer) (for milk-1))) w3)
  "does not fit")
(test-error "(in ...) naming no container lists the containers"
  (reference (a location ((in sink_area) (for milk-1))) w3)
  "is no container")
(test-error "(in ...) and (on ...) together are refused"
  (reference (a location ((in ,drawer) (on kitchen) (for milk-1))) w3)
  "leave out (on ...)")

(define opened (set-joint-state w3 'kitchen (list (cons drawer-joint 0.4))))
(define closed (set-joint-state opened 'kitchen (list (cons drawer-joint 0.0))))
(test-approx "the spoon rides out with the drawer (the kitchen faces -x)"
  (- (x-of w3 'spoon-1) (x-of opened 'spoon-1)) 0.4 1e-9)
(test "and stays in it, standing"
  (list (inside? opened 'spoon-1 drawer) (stable? opened 'spoon-1)) '(#t #t))
(test-approx "closing brings it back where it was" (pose closed 'spoon-1) (pose w3 'spoon-1) 1e-9)
(test "the milk in the fridge stays where it is" (equal? (pose opened 'milk-1) (pose w3 'milk-1)) #t)
(test-error "a joint past its limit is refused" (set-joint-state w3 'kitchen (list (cons drawer-joint 0.9))) "0.48")
(test "and the world it was asked of is unchanged" (equal? (pose w3 'spoon-1) spoon-place) #t)

;; A closed drawer hides what is inside; open, seen from above, it does not.
(define (seen? w)
  (let ((v (look-at w 'pr2 (car (pose w 'spoon-1)))))
    (visible? v (robot-camera v 'pr2) 'spoon-1)))
(test "closed, the spoon is hidden; open, the robot sees it" (list (seen? w3) (seen? opened)) '(#f #t))

;; ---------------------------------------------------------------------------
;; Object knowledge: designators match subclasses and containers' contents.

(test "(in drawer) finds the spoon" (reference (an object ((in ,drawer))) w3) 'spoon-1)
(test "(type container) finds the milk and the kitchen's containers, objects first"
  (let ((found (begin (set-current-world! w3) (designator-solutions (an object ((type container))) 40))))
    (list (car found) (and (member drawer found) #t) (and (member 'iai_fridge_main found) #t)
          (member 'spoon-1 found)))
  '(milk-1 #t #t #f))
(test "(type cutlery) finds the spoon" (reference (an object ((type cutlery))) w3) 'spoon-1)
(test "in the default kitchen, (type drinking-vessel) finds its cups"
  (begin (set-current-world! (kitchen-world)) (designator-solutions (an object ((type drinking-vessel))) 5))
  '(cup-1))

;; ---------------------------------------------------------------------------
;; Opening and closing in projection: the hand on the handle, the joint moved, what is
;; inside riding along; blocked motions fail with the step and the reason.

(define near-drawer (assert-pose w2 'pr2 (make-pose 0.35 0.9 0)))
(define (perform-in w action)
  (car (top-level (set-current-world! w) (perform action))))
(define (failure-of w action)
  (caddr (top-level
           (set-current-world! w)
           (with-failure-handling ((container-opening-failure (f) (return (list (failure-kind f) (failure-message f)))))
             (perform action)
             'performed))))
(define opened-by-hand (perform-in near-drawer (an action ((type opening) (object ,drawer) (distance 0.4) (arm right)))))
(test-approx "opening pulls the drawer 0.4 m out" (cdr (assoc drawer-joint (joint-state opened-by-hand 'kitchen))) 0.4 1e-9)
(test-approx "and the spoon comes out with it" (- (x-of near-drawer 'spoon-1) (x-of opened-by-hand 'spoon-1)) 0.4 1e-9)
(define closed-by-hand (perform-in opened-by-hand (an action ((type closing) (object ,drawer) (arm right)))))
(test-approx "closing pushes it back, the spoon with it" (pose closed-by-hand 'spoon-1) (pose near-drawer 'spoon-1) 1e-9)
(test "closing what is closed is a failure saying so"
  (failure-of near-drawer (an action ((type closing) (object ,drawer))))
  (list 'container-opening-failure
        "sink_area_left_upper_drawer_main is closed already (sink_area_left_upper_drawer_main_joint at 0.000)"))
(test-error "opening past the joint's limits is an error naming them"
  (perform-in near-drawer (an action ((type opening) (object ,drawer) (distance 0.9))))
  "goes past `sink_area_left_upper_drawer_main_joint`'s travel from 0.000 to 0.480; at most 0.480")
(test-error "opening what is no container lists the containers"
  (perform-in near-drawer (an action ((type opening) (object sink_area))))
  "the containers of `kitchen`")
(define boxed (assert-object near-drawer 'box 'box-1 (make-pose 1.0 1.15 0.6)))
(test "a box in front of the drawer stops it, at the step it is met"
  (let ((f (failure-of boxed (an action ((type opening) (object ,drawer) (distance 0.4) (arm right))))))
    (list (car f) (string-contains? (cadr f) "sink_area_left_upper_drawer_main would hit box-1 while it moves (step 6 of 22")))
  '(container-opening-failure #t))
(test "a robot too far away cannot hold the handle"
  (let ((f (failure-of (assert-pose w2 'pr2 (make-pose 0.0 0.9 0)) (an action ((type opening) (object ,drawer))))))
    (string-contains? (cadr f) "cannot hold the handle of sink_area_left_upper_drawer_main"))
  #t)
(test-approx "the fridge door opens all the way with the right hand from in front of it"
  (let ((w (perform-in (assert-pose w3 'pr2 (make-pose 0.35 -0.9 0)) (an action ((type opening) (object iai_fridge_main) (arm right))))))
    (cdr (assoc 'iai_fridge_door_joint (joint-state w 'kitchen))))
  1.57079632679 1e-9)
(test "a door swinging into the arm that pulls it stops"
  (let ((f (failure-of (assert-pose w3 'pr2 (make-pose 0.8 -1.1 0)) (an action ((type opening) (object iai_fridge_main) (arm right))))))
    (string-contains? (cadr f) "would hit iai_fridge_door while moving iai_fridge_main"))
  #t)

;; Taking from a container: the hand must get past its walls and its door (pickable?), which
;; a (to reach) location asks of an object inside one.
(define milk-shelf (assert-pose (assert-pose w3 'milk-1 (make-pose 1.5675 -1.111 0.5322)) 'pr2 (make-pose 0.85 -0.9 0)))
(test "the milk on the fridge's shelf: reachable either way, taken only with the door open"
  (list (reachable? milk-shelf 'pr2 'milk-1)
        (pickable? milk-shelf 'pr2 'milk-1)
        (pickable? (set-joint-state milk-shelf 'kitchen '((iai_fridge_door_joint . 1.5))) 'pr2 'milk-1))
  '(#t #f #t))
(define (asks-pickable? w o)
  (set-current-world! w)
  (string-contains? (value->string (designator->query (a location ((to reach) (object ,o))))) "pickableo"))
(test "a place to reach what is in the fridge asks that the robot can take it; on a counter not"
  (list (asks-pickable? milk-shelf 'milk-1) (asks-pickable? (kitchen-world) 'cup-1))
  '(#t #f))

;; Where to stand to open or close a container: a (to open) / (to close) location makes the
;; opening motion at each place it tries (opens?), so from its solution the opening works.
(test "how far an opening goes: by a distance or an angle from closed, else all the way"
  (list (opening-target w3 drawer 0.3) (opening-target w3 'iai_fridge_main))
  '(0.3 1.57079632679))
(test-error "opening by nothing is an error saying what is accepted"
  (opening-target w3 drawer 0) "it must be more than 0 and at most 0.480")
(test-error "opening past the travel is an error naming it"
  (opening-target w3 'iai_fridge_main 2) "at most 1.571")
(test "from in front of the fridge the right hand opens it; from where the door swings into it, not"
  (list (opens? (assert-pose w3 'pr2 (make-pose 0.35 -0.9 0)) 'pr2 'iai_fridge_main 1.5 'right)
        (opens? (assert-pose w3 'pr2 (make-pose 0.8 -1.1 0)) 'pr2 'iai_fridge_main 1.5 'right))
  '(#t #f))
(define far-from-fridge (assert-pose w3 'pr2 (make-pose 0.3 0.9 0)))
(define to-open (a location ((to open) (object iai_fridge_main) (angle 1.1))))
(define open-place (reference to-open far-from-fridge))
(test-approx "from the place a (to open) location gives, the door opens as far as it asked"
  (let ((w (perform-in (assert-pose far-from-fridge 'pr2 open-place)
                       (an action ((type opening) (object iai_fridge_main) (angle 1.1))))))
    (cdr (assoc 'iai_fridge_door_joint (joint-state w 'kitchen))))
  1.1 1e-9)
(test "the (to open) location's query asks openso and the explanation says what it checks"
  (begin
    (set-current-world! far-from-fridge)
    (list (string-contains? (value->string (designator->query to-open)) "(openso")
          (string-contains? (%explain-designator to-open) "a free arm moves iai_fridge_main to 1.100")))
  '(#t #t))
(test "closing from a place a (to close) location gives"
  (let* ((open (set-joint-state far-from-fridge 'kitchen '((iai_fridge_door_joint . 1.1))))
         (here (reference (a location ((to close) (object iai_fridge_main))) open))
         (w (perform-in (assert-pose open 'pr2 here) (an action ((type closing) (object iai_fridge_main))))))
    (cdr (assoc 'iai_fridge_door_joint (joint-state w 'kitchen))))
  0.0)
(test "a place to close what is closed is no place: a failure saying so"
  (caddr (top-level
           (set-current-world! far-from-fridge)
           (with-failure-handling ((location-not-found (f) (return (failure-message f))))
             (reference (a location ((to close) (object iai_fridge_main)))))))
  "iai_fridge_main is closed already (`iai_fridge_door_joint` at 0.000): there is nothing to stand there for")
(test-error "(to open) of what is no container lists the containers"
  (reference (a location ((to open) (object sink_area))) far-from-fridge)
  "the containers of `kitchen`")
(test-error "how far is for (to open) only"
  (reference (a location ((to reach) (object milk-1) (angle 1.0))) far-from-fridge)
  "(angle ...) says how far (to open) opens a container; (to reach) does not take it")
