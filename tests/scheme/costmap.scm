;; Costmaps from Scheme: constraint constructors, building, sampling, the relational
;; interface and pictures. Seeded, so the numbers are the same on every machine.

(define k (kitchen-world))
(define cm (make-costmap k (placing 'cup-1) (on 'counter) (reachable 'pr2 'left) (occupancy)))
(define (close? a b) (< (abs (- a b)) 1e-6))
(define (x-of p) (car (car p)))
(define (y-of p) (cadr (car p)))
(define (z-of p) (caddr (car p)))
(define (all? pred xs) (if (null? xs) #t (and (pred (car xs)) (all? pred (cdr xs)))))

(test "constraints are values" (constraint? (on 'counter)) #t)
(test "they print as they read" (value->string (reachable 'pr2 'left))
  "#<constraint reachable by left arm of pr2>")
(test "equal constraints are equal" (equal? (near 'bowl-1) (near 'bowl-1)) #t)
(test "a costmap" (costmap? cm) #t)
(test "it keeps its constraints" (costmap-constraints cm)
  '("placing cup-1" "on counter" "reachable by left arm of pr2" "occupancy (padding 0.020 m)"))
(test "a sample is a pose" (length (car (costmap-sample cm))) 3)
(test "samples stand on the counter: the cup's base 0.1 mm above its top"
  (all? (lambda (p) (close? (z-of p) 0.9001)) (costmap-samples cm 50)) #t)
(test "samples lie on the counter's top"
  (all? (lambda (p) (and (> (x-of p) 1.10) (< (x-of p) 1.70) (> (y-of p) 0.0) (< (y-of p) 1.2)))
        (costmap-samples cm 50))
  #t)
(test "each sample is where the costmap is > 0"
  (all? (lambda (p) (> (costmap-value cm (x-of p) (y-of p)) 0)) (costmap-samples cm 50)) #t)
(test "and nowhere else: not on the floor" (costmap-value cm 0.0 0.0) 0.0)
(test "the values sum to one over the cells"
  (let* ((r (costmap-region cm)) (step 0.025))
    (let loop ((x (+ (car r) 0.0125)) (sum 0.0))
      (if (> x (caddr r))
          (close? sum 1.0)
          (loop (+ x step)
                (let inner ((y (+ (cadr r) 0.0125)) (s sum))
                  (if (> y (cadddr r)) s (inner (+ y step) (+ s (costmap-value cm x y)))))))))
  #t)
(test "the same seed gives the same stream"
  (equal? (begin (set-seed! 3) (costmap-samples (make-costmap k (placing 'cup-1) (on 'counter)) 5))
          (begin (set-seed! 3) (costmap-samples (make-costmap k (placing 'cup-1) (on 'counter)) 5)))
  #t)
(test "a coarser resolution has fewer cells"
  (< (costmap-cells (make-costmap k (on 'counter) 'resolution 0.1))
     (costmap-cells (make-costmap k (on 'counter))))
  #t)
(test "lists of constraints are accepted"
  (costmap-cells (make-costmap k (list (placing 'cup-1) (on 'counter))))
  (costmap-cells (make-costmap k (placing 'cup-1) (on 'counter))))
(test "left of the bowl, seen from the robot: larger y"
  (all? (lambda (p) (> (y-of p) 0.85))
        (costmap-samples (make-costmap k (placing 'cup-1) (on 'counter) (left-of 'bowl-1)) 30))
  #t)
(test "a fixed yaw turns every sample"
  (cadr (costmap-sample (make-costmap k (placing 'cup-1) (on 'counter) (fixed-yaw 0))))
  '(0.0 0.0 0.0 1.0))
(test "a Gaussian around a point of the counter peaks there"
  (let ((g (make-costmap k (on 'counter) (gaussian '(1.3 0.3) 0.05))))
    (> (costmap-value g 1.3 0.3) (* 10 (costmap-value g 1.5 0.6))))
  #t)
(test "a camera's visibility range"
  (costmap? (make-costmap k (placing 'cup-1) (on 'counter)
                          (visibility-range (camera-at-link k 'pr2 'wide_stereo_optical_frame) 2.0)))
  #t)

;; The relational interface: the paper's first query, drawing from a costmap.
(test "costmap-poseo generates stable poses"
  (length
    (run 3 (p)
      (fresh (w2)
        (costmap-poseo (make-costmap k (placing 'cup-1) (on 'counter) (occupancy)) p)
        (assert-poseo k 'cup-1 p w2)
        (stableo w2 'cup-1))))
  3)
(test "a bound pose checks membership"
  (run* (q) (costmap-poseo cm (make-pose 1.3 0.6 0.9001)))
  '(_.0))
(test "... and fails off the map"
  (run* (q) (costmap-poseo cm (make-pose 0.0 0.0 0.9)))
  '())
(test-error "the costmap must be bound"
  (run 1 (q p) (costmap-poseo q p)) "the costmap CM must be bound")

;; Pictures.
(test "a picture of a costmap"
  (costmap->png cm (string-append (temp-directory) "/spatula-costmap-test.png") 'samples 20 'width 200)
  (string-append (temp-directory) "/spatula-costmap-test.png"))

;; Bad input.
(test-error "an unknown support" (make-costmap k (on 'countr)) "countr")
(test-error "a resolution <= 0" (make-costmap k (on 'counter) 'resolution 0) "resolution")
(test-error "a grid over the cell limit says how large"
  (make-costmap k (on 'floor) 'resolution 0.0001) "cells")
(test-error "an empty region" (make-costmap k (on 'counter) (region 5 5 6 6)) "empty region")
(test-error "a region without area" (region 1 1 1 2) "holds no area")
(test-error "contradictory constraints name themselves"
  (make-costmap k (on 'counter) (left-of 'bowl-1 'frame 'world) (right-of 'bowl-1 'frame 'world))
  "left of bowl-1 × right of bowl-1: no overlap")
(test-error "occupancy needs the placed object" (make-costmap k (on 'counter) (occupancy)) "placing")
(test-error "not a constraint" (make-costmap k 'counter) "expected a constraint such as (on 'counter)")
(test-error "a bad σ" (gaussian 'plate-1 -1) "σ")
(test-error "a NaN centre" (gaussian (list (/ 0.0 0.0) 1) 0.1) "finite")
(test-error "an unknown option" (on 'counter 'shrnk #f) "'shrink")
(test-error "a robot without arms" (make-costmap k (reachable 'counter 'left)) "counter")
(test-error "a missing folder for the picture"
  (costmap->png cm "/nonexistent/dir/map.png") "does not exist")
(test "the world is unchanged by all of it" (similar-world? k (kitchen-world)) #t)
