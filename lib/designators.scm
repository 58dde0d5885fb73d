;; spatula/designators: designators written as the paper writes them, resolved lazily
;; through the relational layer.
;;
;; (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1)))
;;
;; A location designator compiles (in Rust, spatula/designator-core) into a costmap, the
;; generator of its candidates, and validators; resolving it runs the miniKanren query
;; `designator->query` shows: candidates drawn from the costmap, the object moved there in
;; a copy of the world, each validator a relation over that copy. Candidates turned down
;; are counted by the first validator that failed, so a search that gives up says why.
;;
;; Failures (a location not found, an object not found) are signalled as conditions that
;; the plan language (lib/plans.scm) catches; with no handler they are errors.

(require "spatula/mk")
(require "spatula/failures")
(require "spatula/relations")
(require-builtin spatula/base)
(require-builtin spatula/world)
(require-builtin spatula/physics)
(require-builtin spatula/robot)
(require-builtin spatula/render)
(require-builtin spatula/costmap)
(require-builtin spatula/designator-core)

(provide a an %description reference next-solution designator-solutions designator->query
         designator-parameters set-designator-parameter!
         with-timeout %call-with-timeout %fresh-designator-state!)

;; ---------------------------------------------------------------------------
;; Writing designators. The description is data, as if quasi-quoted: `,x` puts a value
;; in, and nested (an object (...)) forms become designators.

(define-syntax a
  (syntax-rules ()
    ((_ kind description) (make-designator 'kind (%description description)))))

(define-syntax an
  (syntax-rules ()
    ((_ kind description) (make-designator 'kind (%description description)))))

;; The description as data, with `,e` evaluated (Steel's quasiquote does not reach into a
;; macro's pattern variables, so the walk is done here).
(define-syntax %description
  (syntax-rules (unquote)
    ((_ (unquote e)) e)
    ((_ (x . y)) (cons (%description x) (%description y)))
    ((_ x) 'x)))

;; ---------------------------------------------------------------------------
;; Parameters of resolution.

(define *max-samples* (box 500))
(define *min-distance* (box 0.05))

;; How a location's candidates are checked: 'parallel (in Rust, `threads` at a time, the
;; default) or 'relational (the miniKanren query designator->query shows). Both give the
;; same solutions, candidates tried and rejection counts.
(define *search* (box 'parallel))
(define *threads* (box (%default-threads)))

;; New boxes for a session cloned from a template (Rust's SessionTemplate): an engine's
;; clone shares its boxes, so each session makes its own.
(define (%fresh-designator-state!)
  (set! *max-samples* (box 500))
  (set! *min-distance* (box 0.05))
  (set! *search* (box 'parallel))
  (set! *threads* (box (%default-threads))))

;; -> ((max-samples . 500) (min-distance . 0.05) (search . parallel) (threads . 2))
(define (designator-parameters)
  (list (cons 'max-samples (unbox *max-samples*))
        (cons 'min-distance (unbox *min-distance*))
        (cons 'search (unbox *search*))
        (cons 'threads (unbox *threads*))
        (cons 'trace (%search-trace?))))

(define (%bad-designator-parameter key value what)
  (raise-error (string-append "set-designator-parameter!: " (symbol->string key) " must be "
                              what ", got " (value->string value))))

;; Each parameter: whether a value is accepted, what is, and how it is set.
(define %designator-parameters
  (list
   (list 'max-samples (lambda (v) (and (integer? v) (> v 0))) "a positive integer"
         (lambda (v) (set-box! *max-samples* v)))
   (list 'min-distance (lambda (v) (and (number? v) (>= v 0))) "a number >= 0 (metres)"
         (lambda (v) (set-box! *min-distance* v)))
   (list 'search (lambda (v) (member v '(parallel relational))) "parallel or relational"
         (lambda (v) (set-box! *search* v)))
   (list 'threads (lambda (v) (and (integer? v) (> v 0) (<= v 256))) "an integer from 1 to 256"
         (lambda (v) (set-box! *threads* v)))
   (list 'trace boolean? "#t or #f" (lambda (v) (%set-search-trace! v)))))

(define (set-designator-parameter! key value)
  (let ((entry (assoc key %designator-parameters)))
    (cond
      ((not entry)
       (raise-error (string-append "set-designator-parameter!: unknown parameter "
                                   (value->string key) "; known: max-samples, min-distance, search, threads, trace")))
      (((cadr entry) value) ((cadddr entry) value) (if #f #f))
      (else (%bad-designator-parameter key value (caddr entry))))))

;; ---------------------------------------------------------------------------
;; Limits. (with-timeout seconds expr ...) evaluates the body under a deadline: a
;; designator's search (and `perform`, and `check-time`) past it raises a catchable
;; error "timeout: (with-timeout s ...) ran past its limit"; code that never checks is
;; interrupted half a second later with the whole evaluation. Deadlines nest.

(define-syntax with-timeout
  (syntax-rules ()
    ((_ seconds body ...) (%call-with-timeout seconds (lambda () body ...)))))

(define (%call-with-timeout seconds thunk)
  (dynamic-wind
    (lambda () (%push-deadline! seconds))
    thunk
    (lambda () (%pop-deadline!))))

(define (%need-designator fname d)
  (when (not (designator? d))
    (raise-error (string-append fname ": expected a designator, e.g. (a location ((on counter))), got "
                                (value->string d)))))

;; ---------------------------------------------------------------------------
;; Resolution.

;; Designator [World] -> its solution: a pose (location), a name (object), the resolved
;; parameters (action). Cached: referencing it again gives the same solution. A search
;; for a solution not found yet runs in the world given, else the current world.
(define (reference d . rest)
  (let ((w (if (pair? rest) (car rest) #f)))
    (when (not (designator? d))
      (raise-error (string-append "reference: expected a designator, e.g. (a location ((on counter))), got "
                                  (value->string d))))
    (let ((s (resolve! d w)))
      (if (eq? s %no-solution)
          (fail-with (failure-kind-of d) d (designator-failure d))
          s))))

(define %no-solution (list 'no-solution))

(define (failure-kind-of d)
  (let ((k (designator-kind d)))
    (cond ((equal? k 'location) 'location-not-found)
          ((equal? k 'object) 'object-not-found)
          (else 'designator-not-resolved))))

;; Solution of d, searching as far as needed; %no-solution when the chain gives out.
(define (resolve! d w)
  (%resolve-from d (designator-index d) (if w w (current-world))))

;; Loops in this library are top-level functions with their state as arguments: Steel
;; 0.8.3 never frees a named let's (or an inner recursive define's) closure, nor what it
;; captures, so a loop closing over a designator or a world leaked it on every call.
(define (%resolve-from d i w)
  (let ((have (%designator-solutions d)))
    (cond
      ((< i (length have)) (list-ref have i))
      ((search-one! d w) (%resolve-from d i w))
      (else %no-solution))))

;; Finds the chain's next solution and records it; #f (with the failure recorded) if none.
(define (search-one! d w)
  (let ((k (designator-kind d)))
    (cond
      ((equal? k 'location) (search-location! d w))
      ((equal? k 'object) (search-object! d w))
      (else (search-action! d w)))))

;; Designator [World] -> (Designator | #f): the designator for the next solution, at
;; least min-distance from every earlier one (locations) or another object (objects),
;; searched in the world given (else the current world).
(define (next-solution d . rest)
  (when (not (designator? d))
    (raise-error (string-append "next-solution: expected a designator, got " (value->string d))))
  (let ((n (%designator-next d)))
    (if (eq? (resolve! n (if (pair? rest) (car rest) #f)) %no-solution) #f n)))

;; The first n solutions of d's chain from d on (fewer if it gives out).
(define (designator-solutions d n)
  (%need-designator "designator-solutions" d)
  (when (not (and (integer? n) (>= n 0)))
    (raise-error (string-append "designator-solutions: the count must be an integer >= 0, got "
                                (value->string n))))
  (%solutions-from d n '()))

(define (%solutions-from d n acc)
  (if (or (not d) (<= n 0))
      (reverse acc)
      (let ((s (resolve! d #f)))
        (if (eq? s %no-solution)
            (reverse acc)
            (%solutions-from (%designator-next d) (- n 1) (cons s acc))))))

;; ---------------------------------------------------------------------------
;; Locations.

(define (plan-costmap plan) (list-ref plan 0))
(define (plan-placed plan) (list-ref plan 1))
(define (plan-robot plan) (list-ref plan 2))
(define (plan-camera plan) (list-ref plan 3))
(define (plan-validators plan) (list-ref plan 4))

(define (location-plan d w)
  (%location-plan d w (map (lambda (n) (reference n w)) (%designator-nested d))))

;; The plan alone, for printing: the chain's candidate stream and the seeds stay as they were.
(define (location-plan-only d w)
  (%location-plan d w (map (lambda (n) (reference n w)) (%designator-nested d)) #f))

(define (search-location! d w)
  (let* ((plan (location-plan d w)))
    (%designator-start-search! d (unbox *max-samples*))
    (if (not (plan-costmap plan))
        (begin (%designator-fail! d (cadr plan)) #f)
        (search-candidates! d w plan))))

(define (search-candidates! d w plan)
  (let ((found (if (equal? (unbox *search*) 'relational)
                   (let ((answer (run 1 (p) (location-goal d w plan p))))
                     (and (pair? answer)
                          (begin (%designator-add-solution! d (car answer)) #t)))
                   (%designator-search! d w (unbox *max-samples*) (unbox *min-distance*)
                                        (unbox *threads*)))))
    (if found
        #t
        (begin
          (%designator-fail! d
            (string-append "no pose in " (number->string (designator-tried d)) " samples: "
                           (%designator-summary d)))
          #f))))

;; The query of a location designator, as a goal over the fresh pose p.
(define (location-goal d w plan p)
  (let ((placed (plan-placed plan)))
    (if placed
        (fresh (w2)
          (candidateo d p)
          (assert-poseo w placed p w2)
          (checked d (validator-goals d plan w2)))
        (fresh ()
          (candidateo d p)
          (checked d (validator-goals d plan w))))))

;; The validators ((reason . goal) ...) in order, each run to its first answer before the
;; next candidate is drawn: they are checks of a ground world, so nothing is lost, and
;; the search draws candidates in order without interleaving's lookahead (the parallel
;; search's order). A candidate turned down is counted under the first one that failed.
(define (checked d vs)
  (lambda (st) (let ((r (%check-in-order d vs st))) r)))

(define (%check-in-order d vs st)
  (if (null? vs)
      st
      (let ((st2 (first-state (cdr (car vs)) st)))
        (if st2
            (%check-in-order d (cdr vs) st2)
            (begin (%designator-reject! d (car (car vs))) #f)))))

(define (first-state g st)
  (let ((r (%mk-take 1 (lambda () (g st)))))
    (if (pair? r) (car r) #f)))

(define (conj-list gs)
  (if (null? gs)
      succeed
      (let ((g (car gs)) (rest (conj-list (cdr gs))))
        (fresh () g rest))))

;; The candidate stream: poses from the chain's costmap sampler, at most max-samples per
;; search, none within min-distance of an earlier solution.
(define (candidateo d p)
  (lambda (st) (candidate-stream st p d)))

(define (candidate-stream st p d)
  (if (>= (designator-tried d) (unbox *max-samples*))
      #f
      (let ((pose (%designator-draw! d)))
        (cond
          ((not pose) #f)
          ((near-earlier? d pose)
           (%designator-reject! d "near an earlier solution")
           (suspend (candidate-stream st p d)))
          (else
           (let ((st2 ((== p pose) st)))
             (if st2
                 (cons st2 (suspend (candidate-stream st p d)))
                 (suspend (candidate-stream st p d)))))))))

(define (near-earlier? d pose)
  (let ((m (unbox *min-distance*)))
    (and (> m 0) (%near-any? (%designator-solutions d) pose m))))

(define (%near-any? ss pose m)
  (cond ((null? ss) #f)
        ((< (pose-distance (car ss) pose) m) #t)
        (else (%near-any? (cdr ss) pose m))))

;; The validators as (reason . goal), in order.
(define (validator-goals d plan w2)
  (map (lambda (v) (cons (car v) (validator-goal (cdr v) plan w2)))
       (plan-validators plan)))

(define (check-goal ok?) (if ok? succeed fail))

;; Each validator (its name is Rust's `Validator::name`): the goal it is over the world w2 (a
;; logic variable bound by assert-poseo), and the same goal as it prints in a query over the
;; world named `world` -- one entry each, so the two cannot drift apart. Both take the
;; validator's object o (collision-free has none: it is about the object placed), the robot
;; and the object placed.
(define (%lets-go? o robot placed)
  (and placed (not (equal? placed o)) (not (equal? placed robot))))

(define %validators
  (list
   (list 'stable
         (lambda (w2 o robot placed) (stableo w2 o))
         (lambda (world o robot placed) `(stableo ,world ',o)))
   ;; The object placed is let go of there (detached): its hand is free for the others.
   (list 'reachable
         (lambda (w2 o robot placed)
           (if (%lets-go? o robot placed)
               (project (w2) (reachableo (detach w2 placed) robot o))
               (reachableo w2 robot o)))
         (lambda (world o robot placed)
           (if (%lets-go? o robot placed)
               `(project (,world) (reachableo (detach ,world ',placed) ',robot ',o))
               `(reachableo ,world ',robot ',o))))
   (list 'pickable
         (lambda (w2 o robot placed) (pickableo w2 robot o))
         (lambda (world o robot placed) `(pickableo ,world ',robot ',o)))
   ;; Its arguments are the container, the joint's target and the arm (#f: any free one).
   (list 'opens
         (lambda (w2 c-t-arm robot placed)
           (openso w2 robot (car c-t-arm) (cadr c-t-arm) (caddr c-t-arm)))
         (lambda (world c-t-arm robot placed)
           `(openso ,world ',robot ',(car c-t-arm) ,(cadr c-t-arm) ',(caddr c-t-arm))))
   ;; Its arguments are the object and the arm.
   (list 'reachable-by-arm
         (lambda (w2 o-arm robot placed) (reachable-armo w2 robot (car o-arm) (cadr o-arm)))
         (lambda (world o-arm robot placed)
           `(reachable-armo ,world ',robot ',(car o-arm) ',(cadr o-arm))))
   (list 'visible
         (lambda (w2 o robot placed) (project (w2) (visibleo w2 (robot-camera w2 robot) o)))
         (lambda (world o robot placed)
           `(project (,world) (visibleo ,world (robot-camera ,world ',robot) ',o))))
   (list 'seen
         (lambda (w2 o robot placed)
           (project (w2) (let ((w3 (turned-to w2 robot o))) (visibleo w3 (robot-camera w3 robot) o))))
         (lambda (world o robot placed)
           `(project (,world)
              (visibleo (turned-to ,world ',robot ',o) (robot-camera (turned-to ,world ',robot ',o) ',robot) ',o))))
   (list 'not-occluding
         (lambda (w2 o robot placed) (project (w2) (not-occludingo w2 (robot-camera w2 robot) o placed)))
         (lambda (world o robot placed)
           `(project (,world) (not-occludingo ,world (robot-camera ,world ',robot) ',o ',placed))))
   (list 'not-blocking
         (lambda (w2 o robot placed) (not-blockingo w2 robot o placed))
         (lambda (world o robot placed) `(not-blockingo ,world ',robot ',o ',placed)))
   (list 'collision-free
         (lambda (w2 _ robot placed) (collision-freeo w2 placed))
         (lambda (world _ robot placed) `(collision-freeo ,world ',placed)))
   ;; Its argument is the pose the placed robot drives from.
   (list 'drivable
         (lambda (w2 start robot placed) (drivableo w2 placed start))
         (lambda (world start robot placed) `(drivableo ,world ',placed ',start)))))

;; The entry of a validator spec (name arguments...); collision-free has no argument,
;; drivable its start pose, reachable-by-arm the list (object arm), opens the list
;; (container target arm), the others their one object.
(define (%validator-entry spec)
  (let ((entry (assoc (car spec) %validators)))
    (when (not entry)
      (raise-error (string-append "designator: unknown validator " (value->string spec))))
    entry))

(define (%validator-argument spec)
  (cond ((null? (cdr spec)) #f)
        ((null? (cddr spec)) (cadr spec))
        (else (cdr spec))))

;; One validator as a relation over the world w2.
(define (validator-goal spec plan w2)
  ((cadr (%validator-entry spec)) w2 (%validator-argument spec) (plan-robot plan) (plan-placed plan)))

;; One validator as it prints in the query over the world named `world`.
(define (validator-form spec plan world)
  ((caddr (%validator-entry spec)) world (%validator-argument spec) (plan-robot plan) (plan-placed plan)))

;; The query a designator is resolved by, as data (what the paper calls translating a
;; designator into a Prolog query).
(define (designator->query d . rest)
  (%need-designator "designator->query" d)
  (when (and (pair? rest) (not (world? (car rest))))
    (raise-error (string-append "designator->query: the world must be a world such as (kitchen-world), got "
                                (value->string (car rest)))))
  (let* ((w (if (pair? rest) (car rest) (or (%designator-world d) (current-world))))
         (k (designator-kind d)))
    (cond
      ((equal? k 'location) (location-query d w))
      ((equal? k 'object) (object-query d w))
      (else `(perform ,d)))))

(define (location-query d w)
  (let ((plan (location-plan-only d w)))
    (if (plan-costmap plan)
        (location-query-of d plan)
        `(fail ,(cadr plan)))))

;; The printed query runs: pasted into a session with `w` bound to the designator's world,
;; (run 1 ...) gives the designator's first solution (the same costmap, built again by its
;; make-costmap call, and the same seed for its candidate stream).
(define (location-query-of d plan)
  (let* ((placed (plan-placed plan))
         (world (if placed 'w2 'w))
         (candidates `(costmap-poseo ,(%costmap-form (plan-costmap plan) 'w) p ,(%designator-seed d)))
         (checks (map (lambda (v) (validator-form (cdr v) plan world)) (plan-validators plan))))
    (if placed
        `(run 1 (p) (fresh (w2) ,candidates (assert-poseo w ',placed p w2) ,@checks))
        `(run 1 (p) ,candidates ,@checks))))

;; ---------------------------------------------------------------------------
;; Objects: every object of the world that has all the properties, in world order.

;; Each object property: its goal for the object o in world w, and the same as it prints in
;; a query (over `w` and `o`), side by side. A value that is a designator is resolved for the
;; goal and printed as the reference that resolves it.
(define %object-properties
  (list
   (list 'name
         (lambda (w o v) (== o v))
         (lambda (v) `(== o ',v)))
   (list 'type
         (lambda (w o v) (typeo w o v))
         (lambda (v) `(typeo w o ',v)))
   (list 'on
         (lambda (w o v) (on-topo w o (if (designator? v) (reference v w) v)))
         (lambda (v) `(on-topo w o ,(%value-form v))))
   (list 'in
         (lambda (w o v) (insideo w o (if (designator? v) (reference v w) v)))
         (lambda (v) `(insideo w o ,(%value-form v))))
   (list 'reachable-by
         (lambda (w o v) (reachableo w v o))
         (lambda (v) `(reachableo w ',v o)))
   (list 'visible-from
         (lambda (w o v) (visibleo w (robot-camera w v) o))
         (lambda (v) `(visibleo w (robot-camera w ',v) o)))))

(define (%object-property key)
  (let ((entry (assoc key %object-properties)))
    (when (not entry)
      (raise-error (string-append "designator: unknown object property " (value->string key))))
    entry))

;; A property's value as it prints: 'name, or (reference (an object (...)) w).
(define (%value-form v)
  (if (designator? v) `(reference ,(%designator-form v) w) `',v))

(define (object-goals d w o)
  (map (lambda (prop) ((cadr (%object-property (car prop))) w o (cadr prop)))
       (%checked-properties d)))

;; The properties checked after the source: all but the type that generates.
(define (%checked-properties d)
  (filter (lambda (p) (not (equal? (car p) 'type)))
          (sort-properties (designator-properties d))))

;; Cheap properties first: name, type, on, then the predicates.
(define (sort-properties props)
  (%properties-from-rank props 0 '()))

(define (%property-rank p)
  (let ((k (car p)))
    (cond ((equal? k 'name) 0) ((equal? k 'type) 1) ((equal? k 'on) 2) ((equal? k 'in) 2) (else 3))))

(define (%properties-from-rank props r acc)
  (if (> r 3)
      acc
      (%properties-from-rank props (+ r 1)
                             (append acc (filter (lambda (p) (= (%property-rank p) r)) props)))))

;; The matches are listed once per world; solutions already given are not given again.
(define (search-object! d w)
  (let* ((known (%designator-world d))
         (cands (if (and known (%designator-candidates d) (similar-world? known w))
                    (%designator-candidates d)
                    (let ((n (designator-get d 'name)))
                      (when (and n (not (object? w n)))
                        (fail-with 'object-not-found d
                          (string-append "no object `" (symbol->string n) "` in the world; known: "
                                         (value->string (object-names w)))))
                      (let ((c (run* (o) (%object-source d w o) (conj-list (object-goals d w o)))))
                        (%designator-set-candidates! d c)
                        (%designator-set-world! d w)
                        c))))
         (given (%designator-solutions d))
         (fresh-ones (filter (lambda (c) (not (member c given))) cands)))
    (if (pair? fresh-ones)
        (begin (%designator-add-solution! d (car fresh-ones)) #t)
        (begin
          (%designator-fail! d
            (if (null? cands)
                "no object in the world has all these properties"
                (string-append "only " (number->string (length cands)) " object(s) match: "
                               (value->string cands))))
          #f))))

;; What an object designator ranges over: the world's objects, and with a (type T) the
;; links of that class too (a drawer, a door: see object-classes).
(define (%object-source d w o)
  (let ((t (designator-get d 'type)))
    (if t (typeo w o t) (objecto w o))))

(define (%object-source-form d)
  (let ((t (designator-get d 'type)))
    (if t `(typeo w o ',t) '(objecto w o))))

(define (object-query d w)
  `(run* (o) ,(%object-source-form d)
     ,@(map (lambda (prop) ((caddr (%object-property (car prop))) (cadr prop)))
            (%checked-properties d))))

;; ---------------------------------------------------------------------------
;; Actions: their parameters, with object and location designators resolved.

(define (search-action! d w)
  (if (> (designator-index d) 0)
      (begin (%designator-fail! d "an action designator has one solution: its parameters") #f)
      (begin
        (%designator-add-solution! d
          (map (lambda (prop)
                 (let ((v (cadr prop)))
                   (list (car prop) (if (designator? v) (reference v w) v))))
               (designator-properties d)))
        #t)))
