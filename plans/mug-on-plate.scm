;; The paper's first query: "find a location for a mug on a plate that is stable".
;;
;;   spatula run plans/mug-on-plate.scm
;;
;; Builds the default kitchen, puts a mug beside the plate on the table, and asks the
;; relational layer for poses on the plate where the mug stands. The belief state `w` is
;; never changed: every candidate is tried in a copy.

;; Where perception put the plate, give or take 2 cm and 0.1 rad (in `spatula project`; as
;; written in a plain run).
(define w
  (vary (assert-object (kitchen-world) 'mug 'mug-1 (make-pose -0.55 0.75 0.75))
        '((pose-noise plate-1 0.02 0.1))))

(displayln "objects: " (object-names w))
(displayln "the plate stands on: " (contacts w 'plate-1))

;; similarWorld(W, Wtmp), randomPoseOn(plate, mug, P), assertPose(mug, P), stable(Wtmp)
(define answers
  (run 3 (p)
    (fresh (w2)
      (pose-ono w 'plate-1 'mug-1 p)
      (assert-poseo w 'mug-1 p w2)
      (stableo w2 'mug-1))))

(displayln "three stable poses for mug-1 on plate-1:")
(for-each (lambda (p) (displayln "  " p)) answers)

(define placed (assert-pose w 'mug-1 (car answers)))
(displayln "mug-1 touches: " (contacts placed 'mug-1))
(displayln "mug-1 stable there? " (stable? placed 'mug-1))
(displayln "whole kitchen stable? " (world-stable? placed))

;; A pose 2 cm past the plate's rim is rejected: the mug tips off.
(define on-rim (assert-pose w 'mug-1 (make-pose -0.55 0.40 0.7701)))
(displayln "mug-1 stable on the rim? " (stable? on-rim 'mug-1))
(displayln "the belief state still has mug-1 at " (pose w 'mug-1))
