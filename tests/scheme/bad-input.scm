;; Bad input: every call gets an error that names the bad value and what is accepted,
;; and leaves the session and every world as they were. This table grows with the
;; vocabulary.

(define k (kitchen-world))
(define before (world-snapshot k))
(define p (make-pose 1.3 0.55 0.9))

;; Unknown types and names.
(test-error "unknown type" (assert-object k 'teapot 't p) "unknown object type `teapot`; known types: bottle")
(test-error "unknown object" (pose k 'mgu) "no object `mgu` in the world; known: floor, counter")
(test-error "unknown object to move" (assert-pose k 'mgu p) "no object `mgu`")
(test-error "unknown object to retract" (retract-object k 'mgu) "no object `mgu`")
(test-error "unknown object in contact?" (contact? k 'cup-1 'mgu) "no object `mgu`")
(test-error "unknown object in contacts" (contacts k 'mgu) "no object `mgu`")
(test-error "unknown object in stable?" (stable? k 'mgu) "no object `mgu`")
(test-error "unknown support for a sampler" (make-pose-sampler k 'shelf 'cup-1 0) "no object `shelf`")
(test-error "unknown type info" (object-type-info k 'teapot) "unknown object type `teapot`")
(test-error "duplicate name" (assert-object k 'mug 'cup-1 p) "`cup-1` is already in the world")

;; Numbers.
(test-error "NaN coordinate" (make-pose +nan.0 0 0) "x (metres) must be a finite number, got +nan.0")
(test-error "infinite coordinate" (make-pose 0 +inf.0 0) "y (metres) must be a finite number, got +inf.0")
(test-error "NaN yaw" (make-pose 0 0 0 +nan.0) "yaw (radians) must be a finite number")
(test-error "NaN in a pose list" (assert-pose k 'cup-1 '((0 +nan.0 0) (0 0 0 1))) "coordinate y is NaN")
(test-error "zero quaternion" (assert-pose k 'cup-1 '((0 0 0) (0 0 0 0))) "quaternion (0 0 0 0) has length 0")
(test-error "pose of the wrong shape" (assert-pose k 'cup-1 '((0 0) (0 0 0 1))) "must be a pose ((x y z) (qx qy qz qw))")
(test-error "pose that is not a list" (assert-pose k 'cup-1 42) "got 42")
(test-error "pose with a symbol" (assert-pose k 'cup-1 '((0 0 a) (0 0 0 1))) "got ((0 0 a) (0 0 0 1))")
(test-error "a string for a number" (make-pose "1" 0 0) "x (metres) must be a number, got \"1\"")
(test-error "zero box size" (box-shape 0.1 0 0.2) "box y size is 0; it must be a positive finite length")
(test-error "negative radius" (cylinder-shape -0.1 0.2) "cylinder radius is -0.1")
(test-error "zero mass" (assert-object k 'mug 'm p 'mass 0) "bad mass: 0; a mass is a positive finite number")
(test-error "negative mass" (assert-object k 'mug 'm p 'mass -1) "bad mass: -1")
(test-error "NaN mass" (assert-object k 'mug 'm p 'mass +nan.0) "'mass (kg) must be a finite number")
(test-error "negative friction" (assert-object k 'mug 'm p 'friction -0.5) "bad friction: -0.5")
(test-error "zero type mass" (define-object-type k 'crate (list (box-shape 0.1 0.1 0.1)) 'mass 0) "bad mass: 0")

;; Types of arguments.
(test-error "a number for a world" (stable? 5 'cup-1) "the world argument must be a world such as (kitchen-world), got 5")
(test-error "a symbol for a world" (object-names 'kitchen) "got kitchen")
(test-error "a number for a name" (pose k 42) "the name must be a symbol such as 'mug, got 42")
(test-error "shapes that are not shapes" (define-object-type k 'crate (list 1 2)) "shapes must be made by box-shape")
(test-error "no shapes" (define-object-type k 'crate '()) "non-empty list of shapes")
(test-error "a bad static flag" (assert-object k 'mug 'm p 'static 'yes) "'static must be #t or #f, got yes")

;; Arity and options.
(test-error "too few arguments" (stable? k) "(stable? world object) takes 2 arguments, got 1")
(test-error "too many arguments" (pose k 'cup-1 'bowl-1) "(pose world name) takes 2 arguments, got 3")
(test-error "unknown option" (assert-object k 'mug 'm p 'colour 'red) "unknown option 'colour; accepted keys: 'mass 'friction 'static 'shapes")
(test-error "an option without a value" (assert-object k 'mug 'm p 'mass) "no value")
(test-error "unknown physics parameter" (set-physics-parameter! 'colour 1) "unknown parameter 'colour; known: 'duration")
(test-error "bad physics parameter" (set-physics-parameter! 'dt -1) "stability parameter dt is -1")
(test-error "bad sampler yaw" (make-pose-sampler k 'counter 'cup-1 0 'yaw 'sideways) "'yaw must be 'keep, 'random or an angle")
(test-error "bad seed" (make-pose-sampler k 'counter 'cup-1 -3) "the seed must be a non-negative integer, got -3")
(test-error "placing an object on itself" (make-pose-sampler k 'cup-1 'cup-1 0) "cannot place `cup-1` on itself")

;; Files.
(test-error "missing mesh" (mesh-shape "tests/data/no-such-mug.stl") "no such file")
(test-error "empty mesh" (mesh-shape "tests/data/empty.obj") "holds no triangles")
(test-error "unknown mesh format" (mesh-shape "tests/scheme/world.scm") "unknown mesh format `.scm`; accepted: .stl, .obj, .dae")
(test-error "bad mesh mode" (mesh-shape "tests/data/wedge.obj" 'voxels) "mode must be 'convex")

(test-error "a moving object with a triangle mesh"
  (assert-object k 'box 'ramp p 'shapes (list (mesh-shape "tests/data/wedge.obj" 'triangles)))
  "needs solid shapes: read the mesh as 'convex, or make the object 'static #t")

;; Relations in modes they do not support (the paper explains why W must be bound).
(test-error "relation with an unbound world" (run 1 (q) (stableo q 'cup-1)) "stableo: the world W must be bound")
(test-error "assert-poseo with an unbound pose" (run 1 (q) (fresh (w2) (assert-poseo k 'cup-1 q w2))) "assert-poseo: the pose P must be bound, got a fresh variable")

;; After all of that, the session still answers, and no world changed.
(test "the session still answers a query"
  (length (run 1 (q) (fresh (w2) (pose-ono k 'counter 'cup-1 q) (assert-poseo k 'cup-1 q w2) (stableo w2 'cup-1))))
  1)
(test "no failed call changed the world" (equal? before (world-snapshot k)) #t)
(test "physics parameters are unchanged by failed calls"
  (cadr (assoc 'dt (physics-parameters))) (/ 1.0 240.0))
