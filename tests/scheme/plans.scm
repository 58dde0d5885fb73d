;; The plan language and projection: failure handling, retries, actions changing the belief
;; world the way the real ones would and failing the way they would.

(set-trace-output! #f)
(define k (kitchen-world))
(define (fails-with kind thunk)
  (let ((o (%attempt thunk)))
    (and (not (car o)) (failure-kind (cdr o)))))

;; ---------------------------------------------------------------------------
;; Failures and their handling

(test "a failure is caught by its kind"
  (with-failure-handling ((object-not-found (f) (return (failure-message f))))
    (fail-with 'object-not-found #f "no mug"))
  "no mug")
(test "a handler for another kind passes it on"
  (fails-with 'object-not-found
    (lambda ()
      (with-failure-handling ((object-not-reachable (f) (return 'wrong)))
        (fail-with 'object-not-found #f "no mug"))))
  'object-not-found)
(test "a handler that neither retries nor returns passes it on"
  (fails-with 'location-not-found
    (lambda ()
      (with-failure-handling ((location-not-found (f) 'shrug))
        (fail-with 'location-not-found #f "nowhere"))))
  'location-not-found)
(test "the innermost handler gets it first"
  (with-failure-handling ((failure (f) (return 'outer)))
    (with-failure-handling ((failure (f) (return 'inner)))
      (fail-with 'manipulation-failure #f "dropped")))
  'inner)
(test "an inner handler that passes it on reaches the outer one"
  (with-failure-handling ((manipulation-failure (f) (return 'outer)))
    (with-failure-handling ((manipulation-failure (f) 'pass))
      (fail-with 'manipulation-failure #f "dropped")))
  'outer)
(test "retry runs the body again, as often as the counter allows"
  (let ((runs (box 0)))
    (with-retry-counters ((tries 2))
      (with-failure-handling ((navigation-failure (f) (do-retry tries (retry)) (return (unbox runs))))
        (set-box! runs (+ 1 (unbox runs)))
        (fail-with 'navigation-failure #f "blocked"))))
  3)
(test "a body that recovers on a retry returns its value"
  (let ((runs (box 0)))
    (with-failure-handling ((failure (f) (retry)))
      (set-box! runs (+ 1 (unbox runs)))
      (if (< (unbox runs) 3) (fail-with 'manipulation-failure #f "slipped") (unbox runs))))
  3)
;; with-next-solutions: each try gets the next solution; the failure passes on when the
;; tries run out, and at once for a kind not named.
(define spot (a location ((on counter) (for cup-1))))
(define (failing-until k kind)
  (let ((runs (box 0)) (seen (box '())))
    (let ((v (with-failure-handling ((failure (f) (return (list 'passed-on (failure-kind f)))))
               (with-next-solutions ((here spot 3)) (manipulation-failure location-not-found)
                 (set-box! runs (+ 1 (unbox runs)))
                 (set-box! seen (cons (designator-index here) (unbox seen)))
                 (if (< (unbox runs) k) (fail-with kind here "not here") (reference here))))))
      (list v (reverse (unbox seen))))))
(test "with-next-solutions runs the body on solution after solution"
  (cadr (failing-until 3 'manipulation-failure)) '(0 1 2))
(test "and returns the value of the try that succeeded: the third solution"
  (equal? (car (failing-until 3 'location-not-found))
          (reference (next-solution (next-solution spot))))
  #t)
(test "with-next-solutions passes the failure on when the tries run out (1 + 3)"
  (failing-until 10 'manipulation-failure) '((passed-on manipulation-failure) (0 1 2 3)))
(test "with-next-solutions passes a kind it does not name on at once"
  (failing-until 10 'object-not-found) '((passed-on object-not-found) (0)))
(test "with-next-solutions with 0 tries runs the body once"
  (with-failure-handling ((failure (f) (return 'passed-on)))
    (with-next-solutions ((here spot 0)) (failure) (fail-with 'manipulation-failure here "no")))
  'passed-on)
(test "try-in-order takes the first branch that does not fail"
  (try-in-order (fail-with 'object-not-found #f "a") 'second 'third)
  'second)
(test "when all fail, the last failure is signalled"
  (fails-with 'object-not-reachable
    (lambda () (try-in-order (fail-with 'object-not-found #f "a") (fail-with 'object-not-reachable #f "b"))))
  'object-not-reachable)
(test "seq and par run their steps in order"
  (let ((b (box '()))) (seq (set-box! b (cons 1 (unbox b))) (par (set-box! b (cons 2 (unbox b))))) (unbox b))
  '(2 1))
(test-error "retry outside a handler is an error" (retry) "only inside a with-failure-handling")
(test "failures carry their designator"
  (let ((d (an object ((type pizza)))))
    (with-failure-handling ((object-not-found (f) (return (equal? (failure-designator f) d))))
      (reference d k)))
  #t)
(test-error "an unhandled failure ends top-level with the failure, its designator and step"
  (top-level (perform (an action ((type picking-up) (object bowl-1)))))
  "object-not-reachable: bowl-1 is out of reach")
(test-error "the message names the plan step"
  (top-level (perform (an action ((type picking-up) (object bowl-1)))))
  "plan step: step 1: (an action ((type picking-up) (object bowl-1)))")

;; ---------------------------------------------------------------------------
;; Projection

(define (project-steps thunk)
  (top-level (thunk) (current-world)))

(define pick (top-level
               (perform (an action ((type looking-at) (target cup-1))))
               (perform (an action ((type picking-up) (object cup-1))))
               (held-objects)))
(test "top-level returns the final world, the trace and the plan's value"
  (list (world? (car pick)) (list? (cadr pick)) (caddr pick)) '(#t #t (cup-1)))
(test "top-level leaves the belief state as it was" (similar-world? (current-world) k) #t)
(test "picking up lifts the cup off the counter" (contacts (car pick) 'cup-1) '())
(test "the trace says what was done" (cadr (cadr pick)) "    looking at cup-1")
(test "a held object moves with the robot"
  (let ((r (top-level
             (perform (an action ((type picking-up) (object cup-1))))
             (let ((before (pose (current-world) 'cup-1)))
               (perform (an action ((type navigating) (location ((0.45 0.6 0.0) (0 0 0 1))))))
               (- (car (car (pose (current-world) 'cup-1))) (car (car before)))))))
    (< (abs (- (caddr r) -0.1)) 1e-9))
  #t)
(test-error "an object out of reach cannot be picked up"
  (top-level (perform (an action ((type picking-up) (object bowl-1))))) "object-not-reachable")
(test-error "putting down what is not held"
  (top-level (perform (an action ((type putting-down) (object cup-1) (location ((1.3 0.3 0.9) (0 0 0 1)))))))
  "manipulation-failure: not holding cup-1")
(test-error "an unknown action type" (perform (an action ((type juggling) (object cup-1))))
  "unknown action type juggling; known: navigating")
(test-error "perform takes action designators" (perform (an object ((type cup)))) "expected an action designator")
(test-error "an action without a key its type needs is an error, not a failure"
  (with-failure-handling ((failure (f) (return 'retried)))
    (perform (an action ((type picking-up)))))
  "perform: (an action ((type picking-up))) needs (object ...); a picking-up action takes (object ...), optionally (arm ...) (grasp ...) and (robot ...)")
(test-error "putting down needs a location"
  (perform (an action ((type putting-down) (object cup-1))))
  "needs (location ...); a putting-down action takes (object ...) (location ...)")
(test-error "a key the action type does not take"
  (perform (an action ((type turning) (object spatula-1) (location cup-1))))
  "(location ...) is not a key of turning; a turning action takes (object ...), optionally (angle ...)")
(test "a malformed action is not traced or counted as a step"
  (caddr (top-level
           (with-handler (lambda (e) 'caught) (perform (an action ((type juggling) (object cup-1)))))
           (plan-trace)))
  '())

;; Putting down needs the arm holding the object to reach the place: from a second pose,
;; 2 m from the counter, the PR2 cannot put the cup back where it was.
(define cup-home (pose k 'cup-1))
(define (put-back-from-afar)
  (top-level
    (perform (an action ((type picking-up) (object cup-1))))
    (perform (an action ((type navigating) (location ((0.2 -1.2 0.0) (0 0 0 1))))))
    (perform (an action ((type putting-down) (object cup-1) (location ,cup-home))))))
(test-error "a place out of the holding arm's reach is a manipulation failure"
  (put-back-from-afar) "manipulation-failure: the left arm of pr2 cannot put cup-1 at (1.300 0.550 ")
(test-error "it says from where and how far"
  (put-back-from-afar) "out of reach from where it stands at (0.200 -1.200 0.000), 2.067 m away; the closest grasp misses by ")
(test "the same place from where the cup was picked up is fine"
  (let ((r (top-level
             (perform (an action ((type picking-up) (object cup-1))))
             (perform (an action ((type putting-down) (object cup-1) (location ,cup-home)))))))
    (equal? (pose (car r) 'cup-1) cup-home))
  #t)

;; Where a held object can go, the hand holding it must reach: standing by the counter's
;; end, the PR2 holding cup-1 in its left hand is offered only places its left arm reaches.
;; Held in no hand (attached as a whole), the same location offers places only the right
;; arm reaches: what a location asked of any arm, and putting down then refused.
(define by-the-end (assert-pose k 'pr2 (make-pose 0.55 1.0 0 0)))
(define in-left (attach by-the-end 'cup-1 'pr2 'left))
(define (%offered d w n acc)
  (if (or (not d) (= n 0))
      (reverse acc)
      (%offered (next-solution d w) w (- n 1) (cons (reference d w) acc))))
(define (offered w n) (%offered (a location ((on counter) (for cup-1) (in-reach cup-1))) w n '()))
(define (left-reaches w ps)
  (map (lambda (p) (reachable? (assert-pose w 'cup-1 p) 'pr2 'cup-1 'left)) ps))
(test "a held object is offered places the hand holding it reaches"
  (left-reaches in-left (offered in-left 6)) '(#t #t #t #t #t #t))
(test "held in no hand, places only the other arm reaches are offered too"
  (let ((whole (attach by-the-end 'cup-1 'pr2)))
    (if (member #f (left-reaches whole (offered whole 6))) #t #f))
  #t)
;; A hand holding something takes nothing else: from where the PR2 stands, only its right
;; arm reaches the mix, so with the spatula in the right hand the mix is out of reach, and
;; with it in the left hand it is not.
(test "only a free hand reaches what the robot does not hold"
  (list (reachable? (attach k 'spatula-1 'pr2 'right) 'pr2 'mondamin)
        (reachable? (attach k 'spatula-1 'pr2 'left) 'pr2 'mondamin)
        (reachable? k 'pr2 'mondamin))
  '(#f #t #t))
(define both-hands (attach (attach k 'cup-1 'pr2 'left) 'spatula-1 'pr2 'right))
(test "with both hands full, nothing else is in reach, and each held thing is in its hand's"
  (list (reachable? both-hands 'pr2 'mondamin) (reachable? both-hands 'pr2 'cup-1)
        (reachable? both-hands 'pr2 'spatula-1))
  '(#f #t #t))
(test-error "with both hands full, a place to reach something else is a location failure naming them"
  (reference (a location ((to reach) (object bowl-1))) both-hands)
  "location-not-found: every arm of `pr2` is holding something (left holds cup-1, right holds spatula-1)")
(define hands-full
  (car (top-level
         (perform (an action ((type picking-up) (object cup-1))))
         (perform (an action ((type picking-up) (object mondamin)))))))
(test "picked up in turn, the cup is in the left hand and the mix in the right"
  (list (holding-arm hands-full 'cup-1) (holding-arm hands-full 'mondamin)) '(left right))
(test "with (arm ...), a place where that full hand reaches is found (to put something there)"
  (pose? (reference (a location ((to reach) (object bowl-1) (arm left))) hands-full))
  #t)
;; Putting an object down frees its hand for the location's other (in-reach ...) checks:
;; holding the spatula in the right hand, a place for it that keeps the mix in reach is one
;; the right hand reaches the mix from, once the spatula is down.
(test "the hand putting something down counts as free for the others"
  (pose? (reference (a location ((on counter) (for spatula-1) (in-reach spatula-1) (in-reach mondamin)))
                    (attach k 'spatula-1 'pr2 'right)))
  #t)
(test "picking up holds the object in the arm that took it"
  (let ((r (top-level (perform (an action ((type picking-up) (object cup-1)))))))
    (list (holder (car r) 'cup-1) (holding-arm (car r) 'cup-1)))
  '(pr2 left))

(define place-loc (a location ((on counter) (for cup-1) (in-reach cup-1))))
(define placed
  (top-level
    (perform (an action ((type picking-up) (object cup-1))))
    (perform (an action ((type putting-down) (object cup-1) (location ,place-loc))))))
(define wp (car placed))
(test "the cup is put down at the designator's solution"
  (equal? (pose wp 'cup-1) (reference place-loc)) #t)
(test "it stands there" (and (stable? wp 'cup-1) (contacts wp 'cup-1)) '(counter))
(test "the robot holds nothing after" (held-objects) '())

;; A plan whose first location turns out blocked recovers with the next solution: a box is
;; put where the first solution is, after it was chosen.
(define blocked-loc (a location ((on counter) (for cup-1) (in-reach cup-1))))
(define first-choice (reference blocked-loc k))
(define recovered
  (let ((here (box blocked-loc)))
    (top-level
      (set-current-world!
        (assert-object (current-world) 'box 'crate first-choice 'mass 1.0
          'shapes (list (shape-at (box-shape 0.1 0.1 0.1) (make-pose 0 0 0.05)))))
      (perform (an action ((type picking-up) (object cup-1))))
      (with-retry-counters ((tries 3))
        (with-failure-handling
            ((manipulation-failure (f)
               (do-retry tries
                 (set-box! here (next-solution (unbox here)))
                 (retry))))
          (perform (an action ((type putting-down) (object cup-1) (location ,(unbox here)))))))
      (unbox here))))
(define wr (car recovered))
(test "the first choice was blocked, so the second solution was used"
  (designator-index (caddr recovered)) 1)
(test "the cup is there, standing"
  (and (equal? (pose wr 'cup-1) (reference (caddr recovered))) (stable? wr 'cup-1)) #t)
(test "the trace shows both attempts"
  (length (filter (lambda (l) (and (> (string-length l) 13)
                                   (equal? (substring l (- (string-length l) 12) (string-length l)) "putting-down")))
                  (cadr recovered)))
  2)

;; Pouring needs the hand holding the mix (the right one) to hold it over the maker: from
;; here it can. (A (to reach) location for the maker, even with (arm right), asks that the
;; arm grasp the maker, not that it hold the mix above it.)
(define poured
  (top-level
    (perform (an action ((type picking-up) (object mondamin))))
    (perform (an action ((type navigating) (location ((0.7 -0.6 0.0) (0 0 0 1))))))
    (perform (an action ((type pouring) (object mondamin) (target pancake-maker))))))
(test "pouring makes a pancake on the maker" (contacts (car poured) 'pancake-1) '(pancake-maker))
(define flipped
  (top-level
    (set-current-world! (car poured))
    (perform (an action ((type flipping) (object pancake-1))))))
(test "a flipped pancake lies where it lay, upside down"
  (let ((before (pose (car poured) 'pancake-1)) (after (pose (car flipped) 'pancake-1)))
    (list (< (abs (- (caddr (car before)) (caddr (car after)))) 0.011)
          (contacts (car flipped) 'pancake-1)))
  '(#t (pancake-maker)))

;; A Scheme error passing through the plan language leaves no handler behind (a stale one
;; made the next unhandled failure jump into a dead continuation: a host panic) and
;; leaves the belief state as it was.
(test "a Scheme error through with-failure-handling"
  (with-handler (lambda (e) 'caught)
    (with-failure-handling ((failure (f) (return 1))) (car '())))
  'caught)
(test "the next unhandled failure is an error, not a crash"
  (with-handler (lambda (e) (error-object-message e)) (fail-with 'object-not-found #f "x"))
  "object-not-found: x")
(define before-error (world-snapshot (current-world)))
(test "a Scheme error inside top-level"
  (with-handler (lambda (e) 'caught)
    (top-level
      (perform (an action ((type navigating) (target ((1.0 2.0 0.0) (0 0 0 1))))))
      (car '())))
  'caught)
(test "top-level restored the belief state after the error"
  (equal? before-error (world-snapshot (current-world))) #t)
(test "and holds nothing" (held-objects) '())
(test "a failure prints as what it says"
  (value->string (make-failure 'location-not-found #f "no pose in 3 samples"))
  "#<failure location-not-found: no pose in 3 samples>")

;; ---------------------------------------------------------------------------
;; Whatever a (to reach) or (to see) location accepts, navigating there accepts too: both
;; apply `collisions`. Here the robot starts against a crate, standing where it would
;; stand to reach the cup (a candidate may not touch what the robot happens to touch now).

;; Navigates to the first n solutions of d in w, each from w; #t when every one succeeds.
(define (navigates-to-all? w d n)
  (or (= n 0)
      (let ((p (reference d w)))
        (and (with-handler (lambda (e) (displayln "  " (error-object-message e)) #f)
               (top-level
                 (set-current-world! w)
                 (perform (an action ((type navigating) (location ,p)))))
               #t)
             (navigates-to-all? w (next-solution d w) (- n 1))))))

(define crated
  (assert-object k 'box 'crate (make-pose 0.92 0.6 0.0) 'mass 5.0 'static #t
    'shapes (list (shape-at (box-shape 0.1 0.6 0.3) (make-pose 0 0 0.15)))))
(test "the robot starts against the crate" (member 'crate (collisions crated 'pr2)) '(crate))
(test "every place to reach the cup is one navigating accepts"
  (navigates-to-all? crated (a location ((to reach) (object cup-1))) 5) #t)
(test "every place to see the bowl is one navigating accepts"
  (navigates-to-all? crated (a location ((to see) (object bowl-1))) 5) #t)
(test "on the default kitchen too, for each object on the counter"
  (map (lambda (o) (navigates-to-all? k (a location ((to reach) (object ,o))) 3))
       '(mondamin cup-1 spatula-1 pancake-maker))
  '(#t #t #t #t))
(test-error "navigating into the crate is a navigation failure naming it"
  (top-level (set-current-world! crated)
             (perform (an action ((type navigating) (location ((0.6 0.6 0.0) (0 0 0 1)))))))
  "navigation-failure: the robot would collide with (crate)")

;; ---------------------------------------------------------------------------
;; Saying how: park-arms, moving-torso, the grippers, a grasp to pick up with.

(define (joint w j) (cdr (assoc j (joint-state w 'pr2))))
(define unparked (set-joint-state k 'pr2 '((l_shoulder_lift_joint . 0.5) (torso_lift_joint . 0.2))))
(define parked-run (top-level (set-current-world! unparked) (perform (an action ((type park-arms))))))
(test "park-arms puts the arms to the description's park posture"
  (joint (car parked-run) 'l_shoulder_lift_joint) -0.264)
(test "and leaves the torso where it was" (joint (car parked-run) 'torso_lift_joint) 0.2)
(test "park-arms of one arm moves only that arm"
  (let ((w (car (top-level (set-current-world! unparked)
                           (perform (an action ((type park-arms) (arm right))))))))
    (list (joint w 'l_shoulder_lift_joint) (joint w 'r_shoulder_lift_joint)))
  '(0.5 -0.256))
(test "moving-torso high, low and to a value"
  (map (lambda (p) (joint (car (top-level (perform (an action ((type moving-torso) (position ,p))))))
                          'torso_lift_joint))
       '(high low 0.1))
  '(0.33 0.0 0.1))
(test-error "a torso position outside the joint's limits is an error naming them"
  (top-level (perform (an action ((type moving-torso) (position 0.5)))))
  "position 0.5 is outside torso_lift_joint's limits [0.0, 0.33]; give high, low or a value between them")
(test "the bad torso position is refused before the step is traced"
  (caddr (top-level (with-handler (lambda (e) 'caught)
                      (perform (an action ((type moving-torso) (position 0.5)))))
                    (plan-trace)))
  '())
(test "closing-gripper closes the gripper, opening-gripper opens it again"
  (let* ((closed (car (top-level (perform (an action ((type closing-gripper) (arm left)))))))
         (opened (car (top-level (set-current-world! closed)
                                 (perform (an action ((type opening-gripper))))))))
    (list (joint closed 'l_gripper_l_finger_joint) (joint opened 'l_gripper_l_finger_joint)))
  '(0.0 0.548))
(test-error "opening the hand that holds the cup would drop it"
  (top-level (perform (an action ((type picking-up) (object cup-1))))
             (perform (an action ((type opening-gripper) (arm left)))))
  "manipulation-failure: opening the left gripper would drop cup-1; put it down instead")
(test "a front grasp asked for is the one taken"
  (cadr (top-level (perform (an action ((type picking-up) (object cup-1) (grasp front))))))
  '("step 1: picking-up" "    cup-1 in the left gripper (front grasp)"))
(test-error "no arm reaches the cup from above"
  (top-level (perform (an action ((type picking-up) (object cup-1) (grasp top)))))
  "object-not-reachable: cup-1 is out of reach of every free arm of pr2 with a top grasp")
(test-error "an unknown grasp is an error"
  (perform (an action ((type picking-up) (object cup-1) (grasp sideways))))
  "perform: unknown grasp sideways; known: side, top, front, back, left, right")
(test-error "putting down with the arm that does not hold it"
  (top-level (perform (an action ((type picking-up) (object cup-1))))
             (perform (an action ((type putting-down) (object cup-1) (arm right) (location ,cup-home)))))
  "manipulation-failure: cup-1 is in the left gripper, not the right")
(test-error "an arm the robot does not have" (perform (an action ((type park-arms) (arm middle))))
  "perform: robot pr2 has no arm middle; arms: (left right)")

;; ---------------------------------------------------------------------------
;; The way there: navigating drives along a path, not through the counter.

;; The far side of the counter, facing away from it (the robot, arms parked, is 1.46 m wide and
;; cannot turn beside the counter): the straight line from the robot runs through it.
(define far-side '((2.2 0.6 0.0) (0.0 0.0 0.0 1.0)))
(test "a short drive in the open is the straight line"
  (let ((route (base-path k 'pr2 (make-pose 0.45 0.6 0))))
    (list (car route) (length (caddr route)) (< (abs (- (cadr route) 0.1)) 1e-9)))
  '(path 2 #t))

;; Walls all around the far side of the counter: the goal is free, the way there is not.
(define (wall w name x y sx sy)
  (assert-object w 'box name (make-pose x y 0.0) 'static #t
    'shapes (list (shape-at (box-shape sx sy 1.0) (make-pose 0 0 0.5)))))
(define penned
  (wall (wall (wall (wall (wall k 'wall-n 2.3 1.9 1.8 0.1) 'wall-s 2.3 -0.9 1.8 0.1)
                    'wall-e 3.2 0.5 0.1 2.9) 'wall-w 1.4 1.55 0.1 0.6)
        'wall-w2 1.4 -0.45 0.1 0.8))
(test "no way into the pen: blocked, naming what the straight line hits"
  (let ((route (base-path penned 'pr2 (make-pose 2.2 0.6 0))))
    (list (car route) (and (member 'counter (cadr route)) #t)))
  '(blocked #t))
(test-error "a goal off the floor is an error naming it and the floor's extent"
  (base-path k 'pr2 (make-pose 30 0 0))
  "is off the floor pr2 stands on (floor)")

;; Navigating drives that path: into the pen it fails (it used to teleport there); to the
;; far side of the open counter it drives around, and the trace says how far.
(test-error "navigating into the pen is a navigation failure saying what blocks the way"
  (top-level (set-current-world! penned)
             (perform (an action ((type navigating) (location ,far-side)))))
  "navigation-failure: no way for pr2 from (0.550 0.600) to (2.200 0.600): the straight line is blocked by counter")
(define around-run
  (top-level (perform (an action ((type navigating) (location ,far-side))))))
(define (driven-line trace)
  (filter (lambda (l) (string-contains? l " m driven")) trace))
(test "navigating to the far side drives around the counter, more than the 1.65 m straight line"
  (list (pose (car around-run) 'pr2) (length (driven-line (cadr around-run)))
        (> (cadr (base-path k 'pr2 (make-pose 2.2 0.6 0))) 2.0))
  (list far-side 1 #t))
;; A (to reach) location applies the same path check: with the far side penned in, no place
;; to stand in the pen is offered, though some reach the mix from there.
(define (solutions d w n)
  (if (= n 0) '() (let ((p (reference d w))) (cons p (solutions (next-solution d w) w (- n 1))))))
(test "in the open kitchen, places to reach the mix on the far side are offered"
  (if (member #t (map (lambda (p) (> (car (car p)) 1.7))
                      (solutions (a location ((to reach) (object mondamin))) k 6)))
      #t #f)
  #t)
(test "with the far side penned in, every place offered is on the robot's side"
  (map (lambda (p) (< (car (car p)) 1.1))
       (solutions (a location ((to reach) (object mondamin))) penned 3))
  '(#t #t #t))
;; The seed stream starts over here, so what earlier tests drew does not decide which
;; candidates come up.
(set-seed! 0)
(define (rejection-reasons d w n)
  (if (= n 0)
      '()
      (begin (reference d w)
             (append (map car (designator-rejections d)) (rejection-reasons (next-solution d w) w (- n 1))))))
(test "the pen's places are turned down for having no path"
  (if (member "no path to it" (rejection-reasons (a location ((to reach) (object mondamin))) penned 3)) #t #f)
  #t)

;; ---------------------------------------------------------------------------
;; The hand's way: approach, lift and retreat; descent and retreat.

;; A bar 3 cm above the cup (a shelf's front edge, thin enough for the camera to see the cup
;; behind it): the cup fits under it, lifting it 5 cm does not.
(define (shelf-over w x y z)
  (assert-object w 'box 'shelf (make-pose x y z) 'static #t
    'shapes (list (box-shape 0.04 0.3 0.02))))
(define cup-top (caddr (cadr (object-bounds k 'cup-1))))
(define shelved (shelf-over k 1.30 0.55 (+ cup-top 0.04)))
(test "the cup under the shelf is still within reach" (reachable? shelved 'pr2 'cup-1) #t)
(test "lifting it through the shelf: the lift fails, naming the shelf"
  (let ((m (pick-motion shelved 'pr2 'left 'cup-1 'side)))
    (list (car m) (cadr m) (caddr m)))
  '(failed lift (shelf)))
(test "without the shelf the same pick's motions are free"
  (car (pick-motion k 'pr2 'left 'cup-1 'side)) 'done)
(define high-shelf (shelf-over k 1.30 0.55 (+ cup-top 0.25)))
(test "a shelf high enough leaves the lift free"
  (car (pick-motion high-shelf 'pr2 'left 'cup-1 'side)) 'done)

;; Putting the cup down under a low shelf beside where it stood: the descent hits it.
(define holding-cup
  (top-level (perform (an action ((type picking-up) (object cup-1))))))
(test "the cup can go down in the open"
  (car (place-motion (car holding-cup) 'pr2 'left 'cup-1 (make-pose 1.25 0.75 0.9) 'side))
  'done)
(test "but not under a shelf it would pass through on the way down"
  (let ((m (place-motion (shelf-over (car holding-cup) 1.25 0.75 (+ 0.9 0.13)) 'pr2 'left 'cup-1
                         (make-pose 1.25 0.75 0.9) 'side)))
    (list (car m) (cadr m) (caddr m)))
  '(failed descent (shelf)))

;; What the robot picks up is attached to it and rides along; putting it down detaches it.
(test "picked up: the cup is attached to the robot"
  (attached (car holding-cup) 'pr2) '(cup-1))
(test "it keeps its place beside the robot as the robot drives"
  (let* ((w (car holding-cup))
         (before (pose-relative (pose w 'pr2) (pose w 'cup-1)))
         (driven (car (top-level (set-current-world! w)
                                 (perform (an action ((type navigating) (location ((0.45 0.6 0.0) (0 0 0 1))))))))))
    (< (pose-distance before (pose-relative (pose driven 'pr2) (pose driven 'cup-1))) 1e-9))
  #t)
(test "put down, it is attached to nothing"
  (let ((w (car (top-level (perform (an action ((type picking-up) (object cup-1))))
                           (perform (an action ((type putting-down) (object cup-1)
                                                (location ((1.25 0.75 0.9) (0 0 0 1))))))))))
    (attached w 'pr2))
  '())

;; Pouring brings the bottle down over the target: under a shelf over the pancake maker the
;; way down hits it (pouring used to check only that the hand reached the maker).
(define (pour-run w)
  (top-level
    (set-current-world! w)
    (perform (an action ((type picking-up) (object mondamin))))
    (perform (an action ((type navigating) (location ,(make-pose 0.75 -0.3 0)))))
    (perform (an action ((type pouring) (object mondamin) (target pancake-maker))))))
(test "pouring onto the pancake maker in the open goes through"
  (caddr (pour-run k)) 'pancake-1)
(test-error "pouring under a shelf over the pancake maker is a manipulation failure naming it"
  (pour-run (shelf-over k 1.40 -0.30 1.20))
  "manipulation-failure: cannot pour mondamin onto pancake-maker: the right arm's side grasp: mondamin or the right arm of pr2 would hit shelf during the approach")

;; Pouring needs the hand that holds the bottle over the target.
(test-error "pouring onto a target out of the holding hand's reach is a manipulation failure"
  (top-level
    (perform (an action ((type picking-up) (object mondamin))))
    (perform (an action ((type pouring) (object mondamin) (target plate-1)))))
  "manipulation-failure: the right arm of pr2 cannot pour mondamin onto plate-1: out of reach")

;; Picking up and putting down make those motions: under the low shelf the cup cannot be
;; taken (it used to be), nor put down where its way down passes through a shelf.
(test-error "picking up the cup under the low shelf is a manipulation failure naming the shelf"
  (top-level (set-current-world! shelved)
             (perform (an action ((type picking-up) (object cup-1)))))
  "manipulation-failure: cannot pick up cup-1: the left arm's side grasp: ")
(test "the failure names the shelf"
  (with-handler (lambda (e) (string-contains? (error-object-message e) "would hit shelf during the lift"))
    (top-level (set-current-world! shelved)
               (perform (an action ((type picking-up) (object cup-1))))))
  #t)
(test-error "putting the cup down through a shelf is a manipulation failure naming it"
  (top-level (set-current-world! (shelf-over k 1.25 0.75 (+ 0.9 0.13)))
             (perform (an action ((type picking-up) (object cup-1))))
             (perform (an action ((type putting-down) (object cup-1)
                                  (location ((1.25 0.75 0.9) (0 0 0 1)))))))
  "manipulation-failure: cannot put cup-1 down at (1.250 0.750 0.900): the left arm's side grasp: ")
(test "without the shelf the same pick and place go through"
  (pose (car (top-level (perform (an action ((type picking-up) (object cup-1))))
                        (perform (an action ((type putting-down) (object cup-1)
                                             (location ((1.25 0.75 0.9) (0 0 0 1))))))))
        'cup-1)
  '((1.25 0.75 0.9) (0.0 0.0 0.0 1.0)))

;; Looking at a pose: the head turns onto its position (several things kept in view).
(test "looking at a pose turns the camera onto it"
  (let ((r (top-level (perform (an action ((type looking-at) (target ((1.3 0.6 0.9) (0 0 0 1)))))))))
    (list (cadr r) (visible? (car r) (robot-camera (car r) 'pr2) 'cup-1)))
  '(("step 1: looking-at" "    looking at (1.300 0.600 0.900)") #t))
