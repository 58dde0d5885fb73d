;; A small plan for the tests of `spatula project` (tests/project.rs): the bottle is there
;; in about half the worlds, the cup 30 cm from where it was written (at times inside the
;; stove: an invalid world), and every fifth world raises a Scheme error.
(define belief (vary (kitchen-world) '((present mondamin 0.5) (pose-noise cup-1 0.3 0))))
(set-current-world! belief)
(when (and (world-seed) (= 0 (modulo (world-seed) 5)))
  (car '()))
(define result
  (top-level
    (perform (an action ((type park-arms))))
    (reference (an object ((type bottle))))))
(displayln "found " (caddr result))
