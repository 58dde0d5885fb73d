;; Relations over worlds, in every mode the paper gives.

(define k (kitchen-world))
(define w (assert-object k 'mug 'mug-1 (make-pose -0.55 0.75 0.75)))

(test "objecto: a bound name" (run* (q) (objecto k 'cup-1)) '(_.0))
(test "objecto: an unknown name fails" (run* (q) (objecto k 'teapot)) '())
(test "objecto: every object" (run* (o) (objecto k o)) (object-names k))

(test "poseo: bound object" (run* (p) (poseo k 'cup-1 p)) (list (pose k 'cup-1)))
(test "poseo: which object is at this pose" (run* (o) (poseo k o (pose k 'bowl-1))) '(bowl-1))
(test "poseo: all objects with poses" (length (run* (o p) (poseo k o p))) 11)

(test "assert-poseo moves the object in the new world"
  (run* (p) (fresh (w2) (assert-poseo k 'cup-1 (make-pose 1.5 0.6 0.9) w2) (poseo w2 'cup-1 p)))
  (list (make-pose 1.5 0.6 0.9)))
(test "assert-poseo leaves the old world"
  (begin (run* (w2) (assert-poseo k 'cup-1 (make-pose 1.5 0.6 0.9) w2)) (pose k 'cup-1))
  (pose (kitchen-world) 'cup-1))

(test "similar-worldo: a fresh second world is a copy"
  (run* (q) (fresh (w2) (similar-worldo k w2) (objecto w2 'cup-1))) '(_.0))
(test "similar-worldo: a fresh first world"
  (run* (q) (fresh (w1) (similar-worldo w1 k) (objecto w1 'bowl-1))) '(_.0))
(test "similar-worldo: both bound, same"
  (run* (q) (similar-worldo k (world-copy k))) '(_.0))
(test "similar-worldo: both bound, different"
  (run* (q) (similar-worldo k (assert-pose k 'cup-1 (make-pose 1.5 0.6 0.9)))) '())

(test "contacto: both bound, touching" (run* (q) (contacto k 'cup-1 'counter)) '(_.0))
(test "contacto: both bound, apart" (run* (q) (contacto k 'cup-1 'table)) '())
(test "contacto: one bound" (run* (q) (contacto k 'table q)) '(floor plate-1))
(test "contacto: the other bound" (run* (q) (contacto k q 'table)) '(floor plate-1))
(test "contacto: none bound gives every ordered pair"
  (length (run* (a b) (contacto k a b))) 22)
(test "contacto: ordered pairs come both ways"
  (run* (a) (contacto k a 'plate-1)) '(table))
(test "contacto: the same variable twice" (run* (a) (contacto k a a)) '())

(test "stableo: bound object" (run* (q) (stableo k 'cup-1)) '(_.0))
(test "stableo: fresh object enumerates the stable ones" (run* (o) (stableo k o)) (object-names k))
(test "stableo: an unstable object"
  (run* (q) (stableo (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)) 'cup-1)) '())
(test "world-stableo" (run* (q) (world-stableo k)) '(_.0))
(test "world-stableo of a falling cup"
  (run* (q) (world-stableo (assert-pose k 'cup-1 (make-pose 1.3 0.55 1.2)))) '())

;; (and (f x) ...) over a list
(define (andmap* f l) (cond ((null? l) #t) ((f (car l)) (andmap* f (cdr l))) (else #f)))

;; The paper's first query.
(define (mug-on-plate n)
  (run n (p)
    (fresh (w2)
      (pose-ono w 'plate-1 'mug-1 p)
      (assert-poseo w 'mug-1 p w2)
      (stableo w2 'mug-1))))

(define answers (mug-on-plate 3))
(test "the first query gives three answers" (length answers) 3)
(test "every answer is on the plate"
  (map (lambda (p) (pose-on? w 'plate-1 'mug-1 p)) answers) '(#t #t #t))
(test "every answer is stable"
  (map (lambda (p) (stable? (assert-pose w 'mug-1 p) 'mug-1)) answers) '(#t #t #t))
(test "every answer rests on the plate, 0.1 mm above it"
  (map (lambda (p) (caddr (car p))) answers) '(0.7701 0.7701 0.7701))
(test "every answer touches the plate"
  (map (lambda (p) (contacts (assert-pose w 'mug-1 p) 'mug-1)) answers)
  '((plate-1) (plate-1) (plate-1)))
(test "answers differ" (equal? (car answers) (cadr answers)) #f)
(test "the same seed gives the same answers"
  (begin (set-seed! 0) (let ((a (mug-on-plate 3))) (set-seed! 0) (equal? a (mug-on-plate 3))))
  #t)
(test "another seed gives other answers"
  (begin (set-seed! 0) (let ((a (mug-on-plate 1))) (set-seed! 7) (equal? a (mug-on-plate 1))))
  #f)
(test "the belief state is unchanged by the query" (pose w 'mug-1) '((-0.55 0.75 0.75) (0.0 0.0 0.0 1.0)))

(test "pose-ono: an infinite stream, taken lazily"
  (length (run 50 (p) (pose-ono k 'counter 'cup-1 p))) 50)
(test "pose-ono: all candidates lie over the counter"
  (let ((ps (run 50 (p) (pose-ono k 'counter 'cup-1 p))))
    (andmap* (lambda (p) (let ((x (car (car p))) (y (cadr (car p))))
                          (and (<= 1.1 x 1.7) (<= 0.0 y 1.2))))
             ps))
  #t)
(test "pose-ono: a bound pose on the surface" (run* (q) (pose-ono k 'counter 'cup-1 (make-pose 1.3 0.3 0.9001))) '(_.0))
(test "pose-ono: a bound pose off the surface" (run* (q) (pose-ono k 'counter 'cup-1 (make-pose 1.3 0.3 1.5))) '())
(test "pose-ono: a bound pose beside the counter" (run* (q) (pose-ono k 'counter 'cup-1 (make-pose 0.5 0.3 0.9001))) '())
(test "pose-ono: on a round plate, never outside its rim"
  (let ((ps (run 40 (p) (pose-ono w 'plate-1 'mug-1 p))))
    (andmap* (lambda (p) (let ((dx (+ (car (car p)) 0.40)) (dy (- (cadr (car p)) 0.40)))
                           (<= (+ (* dx dx) (* dy dy)) (* 0.13 0.13))))
             ps))
  #t)
(test "pose-ono composes with other goals"
  (length (run 2 (p) (fresh (w2) (pose-ono k 'counter 'cup-1 p) (assert-poseo k 'cup-1 p w2) (stableo w2 'cup-1))))
  2)

;; Modes the paper does not give are errors, never silent failures.
(test-error "stableo needs a world" (run 1 (q) (stableo q 'cup-1)) "W must be bound")
(test-error "contacto needs a world" (run 1 (q) (fresh (w) (contacto w 'a 'b))) "W must be bound")
(test-error "objecto needs a world" (run 1 (q) (objecto q 'cup-1)) "W must be bound")
(test-error "world-stableo needs a world" (run 1 (q) (world-stableo q)) "W must be bound")
(test-error "assert-poseo needs a pose" (run 1 (q) (fresh (w2) (assert-poseo k 'cup-1 q w2))) "P must be bound")
(test-error "assert-poseo needs an object" (run 1 (q) (fresh (w2) (assert-poseo k q (make-pose 0 0 0) w2))) "the object O must be bound")
(test-error "similar-worldo needs a world" (run 1 (q) (fresh (a b) (similar-worldo a b))) "at least one")
(test-error "pose-ono needs a support" (run 1 (q) (fresh (s) (pose-ono k s 'cup-1 q))) "the support must be bound")
(test-error "pose-ono needs a world" (run 1 (q) (fresh (v) (pose-ono v 'counter 'cup-1 q))) "W must be bound")
(test-error "a world argument that is not a world" (run 1 (q) (stableo 42 'cup-1)) "W must be a world, got 42")
(test-error "an unknown object in a relation" (run 1 (q) (stableo k 'teapot)) "no object `teapot`")

(test "no relation changes the world it was given"
  (let ((before (world-snapshot w)))
    (run 2 (p) (fresh (w2) (pose-ono w 'plate-1 'mug-1 p) (assert-poseo w 'mug-1 p w2) (stableo w2 'mug-1)))
    (run* (a b) (contacto w a b))
    (run* (o) (stableo w o))
    (run* (o p) (poseo w o p))
    (equal? before (world-snapshot w)))
  #t)
