;; Breakfast in PyCRAM's kitchen with the real PR2 (both read in place from ../shared):
;; the milk is in the fridge, a spoon in the drawer left of the sink, the bowl on the
;; counter. The robot takes the bowl to the kitchen island; opens the fridge, takes the
;; milk and closes the fridge; opens the drawer, takes the spoon and closes it; and puts
;; each down beside what is there already, so that it stands and the others stay visible
;; and within reach.
;;
;; Run: spatula run plans/breakfast-real-kitchen.scm   (--render DIR: a picture per step)

(define pycram "../shared/data/pycram/resources/")
(define fridge 'iai_fridge_main)
(define drawer 'sink_area_left_upper_drawer_main)
(define island 'kitchen_island_surface)

;; The belief state: the kitchen, the robot between its counters, the things where they are.
(define kitchen
  (assert-urdf (make-world) 'kitchen (string-append pycram "worlds/kitchen.urdf") (make-pose 0 0 0)))
;; Under `spatula project` the robot starts anywhere in a 40 cm square around (0.2 0.3).
(define with-robot
  (vary (park (assert-urdf kitchen 'pr2 (string-append pycram "robots/pr2.urdf") (make-pose 0.2 0.3 0)) 'pr2)
        '((start-region pr2 (0.0 0.1) (0.4 0.5)))))
(define (put-in w type name place)
  (let ((w1 (assert-object w type name (make-pose 0 0 3))))
    (assert-pose w1 name (reference place w1))))
(define w0
  (let* ((w1 (put-in with-robot 'milk 'milk-1 (a location ((in ,fridge) (for milk-1)))))
         (w2 (put-in w1 'spoon 'spoon-1 (a location ((in ,drawer) (for spoon-1) (near sink_area_left_upper_drawer_handle)))))
         (w3 (put-in w2 'bowl 'bowl-1 (a location ((on kitchen) (for bowl-1) (near spoon-1))))))
    w3))

(define milk (an object ((type milk) (in ,fridge))))
(define spoon (an object ((type cutlery) (in ,drawer))))
(define bowl (an object ((type bowl))))

;; As a CRAM plan does: the arms parked and the torso down before the robot drives.
(define (go-to loc)
  (perform (an action ((type park-arms))))
  (perform (an action ((type moving-torso) (position low))))
  (perform (an action ((type navigating) (location ,loc)))))

;; Opens (or closes) a container: from where the robot stands if its hand can follow the
;; handle from there, else from a place where it can (a (to open) or (to close) location
;; makes the opening motion at each place it tries).
(define (move-container action c)
  (with-retry-counters ((tries 1))
    (with-failure-handling
        ((container-opening-failure (f)
           (displayln "    " (failure-message f) "; from a place where the robot can")
           (do-retry tries
             (go-to (place-to-move action c))
             (retry))))
      (perform action))))

(define (place-to-move action c)
  (let ((how (or (designator-get action 'angle) (designator-get action 'distance))))
    (make-designator 'location
      (append (list (list 'to (if (equal? (designator-get action 'type) 'closing) 'close 'open))
                    (list 'object c))
              (if how
                  (list (list (if (designator-get action 'angle) 'angle 'distance) how))
                  '())))))

(define (middle-of objects)
  (let* ((w (current-world))
         (ps (map (lambda (o) (car (pose w o))) objects))
         (n (length ps))
         (mean (lambda (k) (/ (apply + (map (lambda (p) (list-ref p k)) ps)) n))))
    (make-pose (mean 0) (mean 1) (mean 2))))

(define (take obj)
  ;; From a place where it is in reach; where the robot does not see it or cannot take it
  ;; from there, from the place's next solution.
  (with-next-solutions ((here (a location ((to reach) (object ,obj))) 6))
      (object-not-visible manipulation-failure)
    (go-to here)
    (perform (an action ((type looking-at) (target ,obj))))
    (perform (an action ((type picking-up) (object ,obj))))))

;; Puts obj on the island near the others (breakfast is laid together), where it stands and
;; the others stay visible and reachable: from a place where the robot reaches the island,
;; looking at the middle of the others; if the hand cannot lower it there, the location's
;; next solution; if no place there keeps the others in view and reach, from the next place.
(define (put-on-island obj others)
  (with-next-solutions
      ((stand (a location ((to reach) (object ,island) (arm ,(holding-arm (current-world) obj)))) 4))
      (location-not-found manipulation-failure)
    (go-to stand)
    (when (pair? others)
      (perform (an action ((type looking-at) (target ,(middle-of others))))))
    (put-down-near obj others)))

(define (put-down-near obj others)
  (with-next-solutions
      ((here (make-designator 'location
               (append (list (list 'on island) (list 'for obj) (list 'in-reach obj))
                       (map (lambda (o) (list 'near o)) others)
                       (map (lambda (o) (list 'visible o)) others)
                       (map (lambda (o) (list 'in-reach o)) others)))
             8))
      (manipulation-failure)
    (perform (an action ((type putting-down) (object ,obj) (location ,here))))))

;; In front of the open fridge the robot has a few hand-widths to stand in: give the
;; searches more samples than the default 500.
(set-designator-parameter! 'max-samples 2000)

(define (breakfast)
  (top-level
    (set-current-world! w0)
    (let ((m (reference milk)) (s (reference spoon)) (b (reference bowl)))
      ;; The bowl first: what comes later is put down beside it, not reached over.
      (take b)
      (put-on-island b '())
      ;; Holding the handle from one place the robot swings the fridge's door about 60
      ;; degrees; it takes the handle again from another to open it the rest of the way.
      (move-container (an action ((type opening) (object ,fridge) (angle 1.1))) fridge)
      (move-container (an action ((type opening) (object ,fridge))) fridge)
      (take m)
      ;; Closing too, in two holds: the door swung back to about 30 degrees, then shut.
      (move-container (an action ((type opening) (object ,fridge) (angle 0.5))) fridge)
      (move-container (an action ((type closing) (object ,fridge))) fridge)
      (put-on-island m (list b))
      ;; Two hands: one holds the spoon while the other closes the drawer.
      (move-container (an action ((type opening) (object ,drawer) (distance 0.45))) drawer)
      (take s)
      (move-container (an action ((type closing) (object ,drawer))) drawer)
      (put-on-island s (list b m))
      (list m s b))))

(define result (breakfast))
(define final (car result))
(displayln "")
(for-each (lambda (o)
            (displayln o " stands on " (contacts final o) ", stable? " (stable? final o)))
          (caddr result))
(displayln "the fridge and the drawer are closed: "
           (map (lambda (j) (cdr (assoc j (joint-state final 'kitchen))))
                '(iai_fridge_door_joint sink_area_left_upper_drawer_main_joint)))
(displayln (length (cadr result)) " trace lines")
