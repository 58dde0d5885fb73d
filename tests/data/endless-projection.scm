;; For the Ctrl-C test of `spatula project` (tests/project.rs): one world in three never
;; ends, the others end at once.
(define (spin) (spin))
(when (= 0 (modulo (world-seed) 3))
  (spin))
(displayln "done")
