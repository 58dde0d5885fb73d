;; Designators: writing them, resolving them through the relational layer, next-solution,
;; failures with reasons. Every solution is checked by calling the predicates on the world
;; it describes, independently of the resolution that found it.

(define k (kitchen-world))
(define cam (camera-at-link k 'pr2 'wide_stereo_optical_frame))
(define (all? pred xs) (if (null? xs) #t (and (pred (car xs)) (all? pred (cdr xs)))))
(define (z-of p) (caddr (car p)))
(define (xy-distance p q)
  (let ((dx (- (car (car p)) (car (car q)))) (dy (- (cadr (car p)) (cadr (car q)))))
    (sqrt (+ (* dx dx) (* dy dy)))))

;; ---------------------------------------------------------------------------
;; Writing them

(define fig7 (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))))

(test "a designator" (designator? fig7) #t)
(test "its kind" (designator-kind fig7) 'location)
(test "it reads back as written" (designator-description fig7)
  "(a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1)))")
(test "its properties" (designator-properties fig7)
  '((on counter) (for cup-1) (visible mondamin) (in-reach cup-1)))
(test "one property" (designator-get fig7 'for) 'cup-1)
(test "an absent one" (designator-get fig7 'near) #f)
(test "the paper's form with (on plane) (name ...)"
  (designator-get (a location ((on plane) (name counter) (for cup-1))) 'name) 'counter)
(define mix 'mondamin)
(test "values are quasi-quoted: ,x puts a value in"
  (designator-get (a location ((on counter) (visible ,mix))) 'visible) 'mondamin)
(test "nested designators are designators"
  (designator? (designator-get (a location ((on (an object ((type counter)))) (for cup-1))) 'on)) #t)
(test-error "an unknown key lists the known ones"
  (a location ((on counter) (colour red))) "no key `colour`; known: on, name, for")
(test-error "a missing value" (a location ((on))) "`(on)` has no value")
(test-error "a value of the wrong kind" (a location ((for 3))) "for takes an object")
(test-error "two values" (a location ((for cup-1 bowl-1))) "it takes one")
(test-error "a key given twice" (a location ((for cup-1) (for bowl-1))) "given twice")
(test-error "an unknown kind" (a place ((on counter))) "unknown designator kind `place`")
(test-error "a description that is not a list of properties" (a location (on counter))
  "a list of (key value) properties")
(test-error "an action needs a type" (an action ((object cup-1))) "needs a type")
(test-error "(to ...) takes reach, see, open or close" (a location ((to fly) (object cup-1))) "reach, see, open or close, got fly")

;; ---------------------------------------------------------------------------
;; The paper's Fig. 7 query: the cup on the counter, the pancake mix visible, the cup
;; reachable.

(define p1 (reference fig7 k))
(define w1 (assert-pose k 'cup-1 p1))
(test "the solution is a pose" (pose? p1) #t)
(test "on the counter, 0.1 mm above its top" (< (abs (- (z-of p1) 0.9001)) 1e-9) #t)
(test "the cup touches the counter there" (contact? w1 'cup-1 'counter) #t)
(test "it is stable there" (stable? w1 'cup-1) #t)
(test "the mix stays visible" (visible? w1 cam 'mondamin) #t)
(test "the cup is reachable there" (reachable? w1 'pr2 'cup-1) #t)
(test "a reference is cached" (equal? (reference fig7) p1) #t)
(test "the world it was resolved in is unchanged" (similar-world? k (kitchen-world)) #t)
(test "samples were drawn" (> (designator-tried fig7) 0) #t)

(define fig7-2 (next-solution fig7))
(define p2 (reference fig7-2))
(define w2 (assert-pose k 'cup-1 p2))
(test "next-solution is a designator" (designator? fig7-2) #t)
(test "for solution 2" (designator-index fig7-2) 1)
(test "the next solution satisfies every constraint too"
  (and (stable? w2 'cup-1) (visible? w2 cam 'mondamin) (reachable? w2 'pr2 'cup-1)
       (contact? w2 'cup-1 'counter))
  #t)
(test "at least min-distance from the first"
  (>= (xy-distance p1 p2) (cdr (assq 'min-distance (designator-parameters)))) #t)
(test "the first designator keeps its solution" (equal? (reference fig7) p1) #t)

;; A flat crate (low enough to hide nothing of the mix) where the second solution is, then
;; the third searched in that world.
(define crated (assert-object k 'box 'crate p2 'static #t
                 'shapes (list (shape-at (box-shape 0.3 0.3 0.02) (make-pose 0 0 0.01)))))
(define fig7-3 (next-solution fig7-2 crated))
(define p-crated (reference fig7-3))
(test "a new search in a changed world samples that world's costmap"
  (< (designator-tried fig7-3) 500) #t)
(test "a next solution searched in a changed world is checked there: clear of the crate"
  (contacts (assert-pose crated 'cup-1 p-crated) 'cup-1) '(counter))

(define five (designator-solutions fig7 5))
(test "five solutions" (length five) 5)
(test "they start with the first two" (and (equal? (car five) p1) (equal? (cadr five) p2)) #t)
(test "the crated solution is the third" (equal? (caddr five) p-crated) #t)
(test "each satisfies every constraint"
  (all? (lambda (p)
          (let ((w (assert-pose k 'cup-1 p)))
            (and (stable? w 'cup-1) (visible? w cam 'mondamin) (reachable? w 'pr2 'cup-1))))
        five)
  #t)
(test "no two closer than min-distance"
  (let loop ((ps five))
    (or (null? ps)
        (and (all? (lambda (q) (>= (xy-distance (car ps) q) 0.05)) (cdr ps)) (loop (cdr ps)))))
  #t)

(test "the query it was resolved by"
  (let ((q (designator->query fig7)))
    (list (car q) (cadr q) (car (cadddr q)) (map car (cddr (cadddr q)))))
  '(run 1 fresh (costmap-poseo assert-poseo reachableo project stableo)))

;; ---------------------------------------------------------------------------
;; More constraints, and failures that say why.

(define beside (a location ((on counter) (for cup-1) (left-of mondamin) (not-occluding mondamin)
                            (not-blocking spatula-1))))
(define pb (reference beside k))
(define wb (assert-pose k 'cup-1 pb))
(test "left of the mix, seen from the robot (its +y)"
  (> (cadr (car pb)) (cadr (car (pose k 'mondamin)))) #t)
(test "the cup hides nothing of the mix" (member 'cup-1 (occluders wb cam 'mondamin)) #f)
(test "and blocks no grasp of the spatula" (member 'cup-1 (blocking wb 'pr2 'spatula-1)) #f)

(test-error "a constraint that leaves no room is a location-not-found failure"
  (reference (a location ((on counter) (for cup-1) (behind mondamin) (in-reach cup-1))) k)
  "location-not-found: behind mondamin: no overlap")
(set-designator-parameter! 'max-samples 40)
;; The robot cannot reach the bowl (README), wherever the cup goes.
(define hidden (a location ((on counter) (for cup-1) (in-reach bowl-1))))
(test-error "a search that gives up counts its samples and why they were turned down"
  (reference hidden k) "no pose in 40 samples: 40 left bowl-1 out of reach")
(test "the reasons are kept" (designator-rejections hidden) '(("left bowl-1 out of reach" 40)))
(test "and the failure" (designator-failure hidden)
  "no pose in 40 samples: 40 left bowl-1 out of reach")
(test "next-solution of a designator with none left is #f"
  (next-solution (a location ((on counter) (for cup-1) (in-reach bowl-1)))) #f)
(set-designator-parameter! 'max-samples 500)
(test-error "parameters are checked" (set-designator-parameter! 'max-samples -1) "positive integer")
(test-error "unknown parameters are named" (set-designator-parameter! 'samples 3) "known: max-samples")
(test-error "an unknown object is an error naming it"
  (reference (a location ((on counter) (for mug-9))) k) "no object `mug-9`")
;; ---------------------------------------------------------------------------
;; The parallel search (the default) and the relational one give the same answers:
;; solutions, candidates tried and rejection counts, whatever the thread count.
(define (search-with mode threads make)
  (set-designator-parameter! 'search mode)
  (set-designator-parameter! 'threads threads)
  (set-seed! 11)
  (let* ((d (make)) (s (designator-solutions d 8)))
    (list s (designator-tried d) (designator-rejections d))))
(define (same-answers? make)
  (let ((r (search-with 'relational 1 make)))
    (and (equal? r (search-with 'parallel 1 make))
         (equal? r (search-with 'parallel 2 make))
         (equal? r (search-with 'parallel 5 make))
         r)))
(define base-spot (lambda () (a location ((to reach) (object cup-1)))))
(define base-answers (same-answers? base-spot))
(test "a robot base spot: the same eight solutions on 1, 2 and 5 threads and relationally"
  (and base-answers (length (car base-answers))) 8)
(test "... with candidates turned down, counted alike"
  (and base-answers (> (cadr (assoc "in collision" (caddr base-answers))) 0)) #t)
(define (many-checks) (a location ((on counter) (for cup-1) (near mondamin) (visible mondamin)
                                    (not-occluding mondamin) (in-reach cup-1))))
(test "five checks per candidate: the same answers"
  (and (same-answers? many-checks) #t) #t)
(set-designator-parameter! 'max-samples 40)
(test "a search that gives up: the same tally on any thread count"
  (and (same-answers? (lambda () (a location ((on counter) (for cup-1) (in-reach bowl-1)))))
       #t) #t)
(set-designator-parameter! 'max-samples 500)
(set-designator-parameter! 'search 'parallel)
(set-designator-parameter! 'threads 2)
(test-error "search takes parallel or relational" (set-designator-parameter! 'search 'fast)
  "search must be parallel or relational, got fast")
(test-error "threads are counted" (set-designator-parameter! 'threads 0)
  "threads must be an integer from 1 to 256, got 0")
(test "the parameters list search, threads and trace"
  (map car (designator-parameters)) '(max-samples min-distance search threads trace))

(test-error "not-occluding is about what is placed"
  (reference (a location ((on counter) (not-occluding mondamin))) k) "add (for name)")
(test-error "a location needs a support or a purpose"
  (reference (a location ((for cup-1))) k) "needs a support")

;; ---------------------------------------------------------------------------
;; Where the robot stands.

(define stand (reference (a location ((to reach) (object cup-1))) k))
(define ws (assert-pose k 'pr2 stand))
(test "standing there, the robot reaches the cup" (reachable? ws 'pr2 'cup-1) #t)
(test "and touches nothing but the floor" (contacts ws 'pr2) '(floor))
(test "it stands on the floor" (< (abs (z-of stand)) 0.01) #t)
(define look (reference (a location ((to see) (object bowl-1))) k))
(define wl (assert-pose k 'pr2 look))
(test "standing there, the robot sees the bowl when it looks"
  (let ((w3 (look-at wl 'pr2 'bowl-1)))
    (visible? w3 (camera-at-link w3 'pr2 'wide_stereo_optical_frame) 'bowl-1))
  #t)
(test-error "(to reach) needs its object" (reference (a location ((to reach))) k) "add (object name)")

;; (arm A): where that arm reaches the object; its printed query asks reachable-armo.
(test "(to reach) with an arm: that arm reaches the object from every place offered"
  (map (lambda (p) (reachable? (assert-pose k 'pr2 p) 'pr2 'cup-1 'left))
       (designator-solutions (a location ((to reach) (object cup-1) (arm left))) 3))
  '(#t #t #t))
(test "its query asks that arm"
  (if (member '(reachable-armo w2 'pr2 'cup-1 'left)
              (cddr (list-ref (designator->query (a location ((to reach) (object cup-1) (arm left))) k) 3)))
      #t #f)
  #t)
(test-error "an arm the robot lacks"
  (reference (a location ((to reach) (object cup-1) (arm middle))) k) "(arm middle)")
(test-error "an arm is for (to reach)"
  (reference (a location ((to see) (object cup-1) (arm left))) k) "it goes with (to reach), (to open) or (to close), not (to see)")
(test-error "an arm is not for placing"
  (reference (a location ((on counter) (for cup-1) (arm left))) k) "(in-reach name) asks the arm holding it")

;; ---------------------------------------------------------------------------
;; Objects and actions.

(test "an object by type" (reference (an object ((type bottle))) k) 'mondamin)
(test "by relation: what stands on the table" (reference (an object ((on table))) k) 'plate-1)
(test "on means on top, not touching from below"
  (designator-solutions (an object ((on counter))) 10)
  '(mondamin cup-1 bowl-1 spatula-1))
(test "by name and type" (reference (an object ((name cup-1) (type cup))) k) 'cup-1)
(test "nested: a location on the support an object designator finds"
  (let ((p (reference (a location ((on (an object ((type table)))) (for cup-1))) k)))
    (contact? (assert-pose k 'cup-1 p) 'cup-1 'table))
  #t)
(test "reachable and visible objects"
  (designator-solutions (an object ((reachable-by pr2) (visible-from pr2))) 10)
  '(mondamin cup-1 spatula-1))
(test-error "no object of that type is an object-not-found failure"
  (reference (an object ((type pizza))) k) "object-not-found")
(test-error "a name not in the world is named"
  (reference (an object ((name mgu))) k) "no object `mgu` in the world")
(test "next-solution walks the matches"
  (reference (next-solution (an object ((on counter))))) 'cup-1)
(test "an action's parameters, designators resolved"
  (reference (an action ((type picking-up) (object (an object ((type cup)))) (arm left))) k)
  '((type picking-up) (object cup-1) (arm left)))

(test "trace is off by default" (cdr (assoc 'trace (designator-parameters))) #f)
(test-error "trace takes a boolean" (set-designator-parameter! 'trace 1) "trace must be #t or #f, got 1")

;; stands-on? asks for contact and the centre over the support, not heights alone: the
;; cup on the counter is as high as the table's top is low enough to pass a height test.
(test "the cup stands on the counter" (stands-on? k 'cup-1 'counter) #t)
(test "and not on the table across the room" (stands-on? k 'cup-1 'table) #f)
(test "a cup lifted off the counter stands on nothing"
  (stands-on? (assert-pose k 'cup-1 (make-pose 1.3 0.55 0.95)) 'cup-1 'counter) #f)

;; Printing a designator's query changes nothing about its search: the same solution
;; with and without asking for the query first (seeds and candidate stream untouched).
(set-seed! 11)
(define quiet (reference (a location ((on counter) (for cup-1) (visible mondamin)))))
(set-seed! 11)
(define asked (a location ((on counter) (for cup-1) (visible mondamin))))
(define asked-query (designator->query asked))
(test "designator->query leaves the search as it was" (reference asked) quiet)

;; `obj` is the name `object` had before: still read.
(test "(to reach) with the old key obj" (pose? (reference (a location ((to reach) (obj cup-1))) k)) #t)
