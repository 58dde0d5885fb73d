;; Contact and stability from Scheme.

(define k (kitchen-world))
(define table-top 0.75)
(define w (assert-object (assert-object (make-world) 'table 'table (make-pose 0 0 0))
                         'plate 'plate (make-pose 0 0 table-top)))

(test "contact? between a support and what stands on it" (contact? k 'counter 'cup-1) #t)
(test "contact? is symmetric" (contact? k 'cup-1 'counter) #t)
(test "contact? of objects apart" (contact? k 'cup-1 'mondamin) #f)
(test "an object does not touch itself" (contact? k 'cup-1 'cup-1) #f)
(test "contacts of the counter"
  (contacts k 'counter) '(floor stove mondamin cup-1 bowl-1 spatula-1))
(test "contact-pairs lists each pair once"
  (contact-pairs k)
  '((floor counter) (floor stove) (floor table) (floor base_link) (counter stove)
    (counter mondamin) (counter cup-1) (counter bowl-1) (counter spatula-1)
    (stove pancake-maker) (table plate-1)))
(test "a gap of 2 mm is not contact"
  (contact? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.902)) 'cup-1 'counter) #f)
(test "a gap of 0.5 mm is contact (within 1 mm)"
  (contact? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.9005)) 'cup-1 'counter) #t)
(test "interpenetration is contact"
  (contact? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.85)) 'cup-1 'counter) #t)
(test "contact-point reports the gap"
  (let ((c (contact-point (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.9005)) 'cup-1 'counter)))
    (< 0.0004 (caddr c) 0.0006))
  #t)
(test "contact-point of objects apart" (contact-point k 'cup-1 'mondamin) #f)

(test "everything in the kitchen is stable" (world-stable? k) #t)
(test "stable-objects of the kitchen" (stable-objects k) (object-names k))
(test "a mug centred on the plate"
  (stable? (assert-object w 'mug 'mug (make-pose 0 0 (+ table-top 0.02))) 'mug) #t)
(test "a mug on the plate's edge falls"
  (stable? (assert-object w 'mug 'mug (make-pose 0.14 0 (+ table-top 0.02))) 'mug) #f)
(test "a cup in mid-air falls"
  (stable? (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)) 'cup-1) #f)
(test "stable-objects leaves out what falls"
  (stable-objects (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)))
  '(floor counter stove table pancake-maker mondamin bowl-1 spatula-1 plate-1 pr2))
(test "world-stable? with a falling cup" (world-stable? (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2))) #f)
(test "static objects are stable" (stable? k 'counter) #t)
(test "stability-report says what moved"
  (let ((r (stability-report (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)) 'cup-1)))
    (cadr (assoc 'moved (cdr (assoc 'cup-1 (cadr (assoc 'objects r)))))))
  #t)

(test "physics parameters have the documented defaults"
  (map car (physics-parameters))
  '(duration dt max-translation max-rotation time-until-sleep placement-gap neighbourhood contact-distance solver-iterations length-unit max-overlap judge shortcut))
(test "motions are judged by the largest seen unless told otherwise"
  (cadr (assoc 'judge (physics-parameters))) 'largest)
(test "judged by where it ends, a cup on the floor after a fall has still moved"
  (begin
    (set-physics-parameter! 'judge 'final)
    (let ((r (stable? (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)) 'cup-1)))
      (set-physics-parameter! 'judge 'largest)
      r))
  #f)
(test "the solver runs rapier's 4 iterations unless told otherwise"
  (cadr (assoc 'solver-iterations (physics-parameters))) 4)
(test-error "solver iterations are whole numbers" (set-physics-parameter! 'solver-iterations 2.5)
  "'solver-iterations must be a whole number from 1 to 64; got 2.5")
(test-error "and at least one" (set-physics-parameter! 'solver-iterations 0)
  "solver-iterations is 0; it must be an integer from 1 to 64")
(test "with one solver iteration a cup resting on the counter is still stable"
  (begin
    (set-physics-parameter! 'solver-iterations 1)
    (let ((r (stable? k 'cup-1)))
      (set-physics-parameter! 'solver-iterations 4)
      r))
  #t)
(test "the solver's tolerances are scaled for household objects: a 10 cm length unit"
  (cadr (assoc 'length-unit (physics-parameters))) 0.1)
(test-error "the length unit is a positive length" (set-physics-parameter! 'length-unit 0)
  "length-unit is 0; it must be a finite positive number")
(test "a bad length unit changes nothing" (cadr (assoc 'length-unit (physics-parameters))) 0.1)
(test "a cup standing on the counter is decided without simulating, and names its support"
  (let ((r (stability-report k 'cup-1)))
    (list (cadr (assoc 'steps r)) (cadr (assoc 'rests-on r))))
  '(0 counter))
(test "with the shortcut off it is simulated, to the same verdict"
  (begin
    (set-physics-parameter! 'shortcut #f)
    (let ((r (stability-report k 'cup-1)) (s (stable? k 'cup-1)))
      (set-physics-parameter! 'shortcut #t)
      (list (> (cadr (assoc 'steps r)) 0) (cadr (assoc 'rests-on r)) s)))
  '(#t #f #t))
(test "a falling cup is simulated" (cadr (assoc 'rests-on (stability-report (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)) 'cup-1))) #f)
(test "a cup placed into the bowl is not stable, and says what it is inside"
  (let* ((inside (assert-pose k 'cup-1 (pose k 'bowl-1)))
         (r (stability-report inside 'cup-1)))
    (list (stable? inside 'cup-1) (cadr (assoc 'steps r)) (car (cadr (assoc 'starts-inside r)))))
  '(#f 0 bowl-1))
(test "with no overlap limit it is simulated"
  (begin
    (set-physics-parameter! 'max-overlap #f)
    (let ((r (stability-report (assert-pose k 'cup-1 (pose k 'bowl-1)) 'cup-1)))
      (set-physics-parameter! 'max-overlap 0.002)
      (list (> (cadr (assoc 'steps r)) 0) (cadr (assoc 'starts-inside r)))))
  '(#t #f))
(test-error "the overlap limit is a positive length" (set-physics-parameter! 'max-overlap 0)
  "max-overlap is 0; it must be a positive number of metres (or #f: no limit)")
(test "a bad overlap limit changes nothing" (cadr (assoc 'max-overlap (physics-parameters))) 0.002)
(test-error "the shortcut is on or off" (set-physics-parameter! 'shortcut 1) "'shortcut is #t")
(test "a bad shortcut value changes nothing" (cadr (assoc 'shortcut (physics-parameters))) #t)
(test-error "judge takes largest or final" (set-physics-parameter! 'judge 'median) "'judge is 'largest")
(test "a looser contact distance finds the 2 mm gap"
  (begin
    (set-physics-parameter! 'contact-distance 0.003)
    (let ((r (contact? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.902)) 'cup-1 'counter)))
      (set-physics-parameter! 'contact-distance 0.001)
      r))
  #t)
(test "a large motion threshold calls a short fall stable"
  (begin
    (set-physics-parameter! 'max-translation 1.0)
    (let ((r (stable? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.95)) 'cup-1)))
      (set-physics-parameter! 'max-translation 0.01)
      r))
  #t)
(test "stability never changes its world"
  (let* ((falling (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)))
         (before (world-snapshot falling)))
    (stable? falling 'cup-1)
    (stable-objects falling)
    (world-stable? falling)
    (equal? before (world-snapshot falling)))
  #t)
