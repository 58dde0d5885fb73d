;; The paper's story, projected on the default kitchen: find the pancake mix, go where it
;; can be reached, pick it up, pour onto the pancake maker, put the mix down on the counter
;; where it stands, keeps the spatula visible and reachable and blocks no grasp of it,
;; flip the pancake with the spatula, serve it on the plate.
;;
;; Run: spatula run plans/pancake.scm
;; Over 100 worlds: spatula project plans/pancake.scm --worlds 100

;; The belief state: the default kitchen, every object where perception put it give or take
;; 2 cm and 0.1 rad (as written in a plain run; world K's under `spatula project`).
(define belief (vary (kitchen-world) '((pose-noise 0.02 0.1))))
(set-current-world! belief)

(define mix (an object ((type bottle) (on counter))))
(define maker (an object ((type pancake-maker))))
(define plate (an object ((type plate))))
(define spatula (an object ((type spatula))))

;; Where the mix goes back: the paper's putting-down location, within reach of the robot
;; where it stands (putting down needs the arm to get there).
(define (put-back-location obj)
  (a location ((on counter) (for ,obj) (in-reach ,obj)
               (visible ,spatula) (in-reach ,spatula) (not-blocking ,spatula) (not-occluding ,spatula))))

;; As a CRAM plan does: the arms parked before the robot drives.
(define (go-to-reach obj)
  (perform (an action ((type park-arms))))
  (perform (an action ((type navigating) (location (a location ((to reach) (object ,obj))))))))

;; Where the hand holding `held` reaches obj: pouring from it, flipping with it, putting it
;; down on obj.
(define (go-to-reach-with held obj)
  (perform (an action ((type park-arms))))
  (perform (an action ((type navigating)
                       (location (a location ((to reach) (object ,obj)
                                              (arm ,(holding-arm (current-world) held)))))))))

;; Pours m onto target from a place where the hand holding m reaches the target; where the
;; hand cannot hold m over it from there, from the place's next solution.
(define (pour-onto m target)
  (with-next-solutions
      ((here (a location ((to reach) (object ,target) (arm ,(holding-arm (current-world) m)))) 4))
      (manipulation-failure)
    (perform (an action ((type park-arms))))
    (perform (an action ((type navigating) (location ,here))))
    (perform (an action ((type pouring) (object ,m) (target ,target))))))

(define (fetch obj)
  (go-to-reach obj)
  (perform (an action ((type looking-at) (target ,obj))))
  (perform (an action ((type picking-up) (object ,obj)))))

;; Puts obj down at loc; if it would not stay there, or the hand holding it cannot lower it
;; there (the location's `in-reach` asks that arm to reach it, not that the way down be
;; free), tries the location's next solution.
(define (put-down obj loc)
  (with-next-solutions ((here loc 3)) (manipulation-failure)
    (perform (an action ((type putting-down) (object ,obj) (location ,here))))))

;; Puts the mix back on the counter from a place where the robot reaches the spatula; when
;; no place there keeps the spatula visible, reachable and unblocked, from the next place.
(define (put-back m)
  (with-next-solutions ((stand (a location ((to reach) (object ,(reference spatula)))) 3))
      (location-not-found)
    (perform (an action ((type park-arms))))
    (perform (an action ((type navigating) (location ,stand))))
    (put-down m (put-back-location m))))

;; The whole plan, projected: (final-world trace pancake). `cargo bench --bench plans`
;; times it.
(define (serve-pancake)
  (top-level
    (let ((m (reference mix)))
      (fetch m)
      (define pancake (pour-onto m (reference maker)))
      (put-back m)
      (perform (an action ((type looking-at) (target ,(reference spatula)))))
      (perform (an action ((type picking-up) (object ,(reference spatula)))))
      (go-to-reach-with (reference spatula) pancake)
      (perform (an action ((type flipping) (object ,pancake) (tool ,(reference spatula)))))
      (perform (an action ((type looking-at) (target ,pancake))))
      (perform (an action ((type picking-up) (object ,pancake))))
      (go-to-reach-with pancake (reference plate))
      (put-down pancake (a location ((on ,(reference plate)) (for ,pancake) (in-reach ,pancake))))
      pancake)))

(displayln "the pancake mix is " (reference mix))
(define result (serve-pancake))
(define final (car result))
(displayln "")
(displayln "served: " (contacts final 'pancake-1))
(displayln "the mix stands on " (contacts final 'mondamin) ", stable? " (stable? final 'mondamin))
(displayln (length (cadr result)) " trace lines; the belief state is unchanged: "
           (similar-world? (current-world) belief))
