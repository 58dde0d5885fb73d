;; The world database from Scheme: immutable worlds, objects, poses, types and shapes.

(define w0 (make-world))
(define w1 (assert-object w0 'plate 'plate-1 (make-pose 0 0 0.75)))
(define w2 (assert-object w1 'mug 'mug-1 (make-pose 0 0 0.77)))

(test "make-world is empty" (object-names w0) '())
(test "assert-object returns a new world" (object-names w2) '(plate-1 mug-1))
(test "the old world is unchanged" (object-names w1) '(plate-1))
(test "object-type" (object-type w2 'mug-1) 'mug)
(test "pose of an object" (pose w2 'mug-1) '((0.0 0.0 0.77) (0.0 0.0 0.0 1.0)))
(test "make-pose with a yaw"
  (map (lambda (x) (/ (round (* x 1000)) 1000)) (cadr (make-pose 0 0 0 1.5707963)))
  '(0.0 0.0 0.707 0.707))
(test "integers are accepted where floats are expected"
  (pose (assert-pose w2 'mug-1 '((1 2 3) (0 0 0 1))) 'mug-1)
  '((1.0 2.0 3.0) (0.0 0.0 0.0 1.0)))
(test "quaternions are normalised"
  (cadr (pose (assert-pose w2 'mug-1 '((0 0 0) (0 0 0 2))) 'mug-1))
  '(0.0 0.0 0.0 1.0))
(test "assert-pose leaves the original"
  (begin (assert-pose w2 'mug-1 (make-pose 1 1 1)) (pose w2 'mug-1))
  '((0.0 0.0 0.77) (0.0 0.0 0.0 1.0)))
(test "retract-object" (object-names (retract-object w2 'plate-1)) '(mug-1))
(test "object?" (list (object? w2 'mug-1) (object? w2 'teapot) (object? w2 5)) '(#t #f #f))
(test "world?" (list (world? w2) (world? 'w2) (world? '())) '(#t #f #f))
(test "pose?" (list (pose? (make-pose 1 2 3)) (pose? '(1 2 3)) (pose? 'p)) '(#t #f #f))
(test "world-copy is the same value" (equal? (world-copy w2) w2) #t)
(test "different worlds are not equal?" (equal? w1 w2) #f)
(test "similar-world? of a copy" (similar-world? w2 (world-copy w2)) #t)
(test "similar-world? after a move"
  (similar-world? w2 (assert-pose w2 'mug-1 (make-pose 0 0 0.7705)))
  #f)
(test "similar-world? within a tolerance"
  (similar-world? w2 (assert-pose w2 'mug-1 (make-pose 0 0 0.7705)) 0.001)
  #t)
(test "object-bounds of the mug: origin at the centre of its base"
  (caddr (car (object-bounds w2 'mug-1)))
  0.77)
(test "object-info" (cadr (assoc 'mass (object-info w2 'mug-1))) 0.32)
(test "the catalog" (and (member 'pancake-maker (object-types w0)) #t) #t)
(test "object-type-info names the origin"
  (string? (object-type-info w0 'bottle)) #t)
(test "kitchen-world objects"
  (object-names (kitchen-world))
  '(floor counter stove table pancake-maker mondamin cup-1 bowl-1 spatula-1 plate-1 pr2))
(test "current-world starts as the kitchen" (object-names (current-world)) (object-names (kitchen-world)))
(test "set-current-world!"
  (begin (set-current-world! w2) (object-names (current-world)))
  '(plate-1 mug-1))

;; Custom types and shapes.
(define crate-world
  (define-object-type w0 'crate (list (shape-at (box-shape 0.4 0.3 0.2) (make-pose 0 0 0.1)))
    'mass 2.5 'friction 0.7 'doc "a wooden crate"))
(define w3 (assert-object crate-world 'crate 'crate-1 (make-pose 1 0 0)))
(test "define-object-type returns a world knowing the type" (object-type w3 'crate-1) 'crate)
(test "the old world does not know it" (and (member 'crate (object-types w0)) #t) #f)
(test "custom mass" (cadr (assoc 'mass (object-info w3 'crate-1))) 2.5)
(test "custom friction" (cadr (assoc 'friction (object-info w3 'crate-1))) 0.7)
(test "custom doc" (object-type-info crate-world 'crate) "a wooden crate")
(test "per-object options"
  (let ((w (assert-object w0 'box 'b (make-pose 0 0 0) 'mass 9 'static #t)))
    (list (cadr (assoc 'mass (object-info w 'b))) (cadr (assoc 'static (object-info w 'b)))))
  '(9.0 #t))
(test "per-object shapes"
  (length (cadr (assoc 'shapes (object-info
    (assert-object w0 'box 'b (make-pose 0 0 0)
      'shapes (list (sphere-shape 0.1) (capsule-shape 0.02 0.1) (cylinder-shape 0.03 0.2)
                    (frustum-shape 0.03 0.05 0.1)))
    'b))))
  4)
(test "a mesh shape from an OBJ file: convex hull"
  (let* ((w (define-object-type w0 'wedge (list (mesh-shape "tests/data/wedge.obj")) 'mass 0.3))
         (w (assert-object w 'wedge 'stop (make-pose 0 0 0))))
    (object-bounds w 'stop))
  '((0.0 0.0 0.0) (0.2 0.1 0.05)))
(test "a mesh shape as exact triangles, scaled"
  (let* ((w (define-object-type w0 'ramp (list (mesh-shape "tests/data/wedge.obj" 'triangles 10))
              'static #t))
         (w (assert-object w 'ramp 'r (make-pose 0 0 0))))
    (cadr (object-bounds w 'r)))
  '(2.0 1.0 0.5))
(test "shapes print what they are" (value->string (cylinder-shape 0.04 0.1)) "#<shape (cylinder 0.04 0.1)>")
(test "worlds print their objects" (value->string w2) "#<world 2 objects: plate-1 mug-1>")

(test "a snapshot is unchanged by every update on the world"
  (let ((before (world-snapshot w2)))
    (assert-pose w2 'mug-1 (make-pose 5 5 5))
    (retract-object w2 'mug-1)
    (assert-object w2 'cup 'c (make-pose 0 0 0))
    (define-object-type w2 'thing (list (sphere-shape 0.1)))
    (equal? before (world-snapshot w2)))
  #t)
