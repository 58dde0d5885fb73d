;; spatula/relations: miniKanren goals over worlds, grounded in the Rust predicates.
;;
;; Each goal walks its arguments in the current substitution first (as `project` does),
;; then picks its mode by which arguments are bound. A mode the paper does not give is an
;; error that says which argument must be bound, never a silent failure. Unknown object
;; names are errors too (objecto, a membership test, simply fails).

(require "spatula/mk")
(require-builtin spatula/base)
(require-builtin spatula/logic)
(require-builtin spatula/world)
(require-builtin spatula/physics)
(require-builtin spatula/sampling)
(require-builtin spatula/robot)
(require-builtin spatula/render)
(require-builtin spatula/costmap)

(provide objecto typeo insideo poseo assert-poseo similar-worldo contacto on-topo stableo world-stableo
         pose-ono costmap-poseo link-poseo reachableo reachable-armo pickableo openso blockingo not-blockingo
         visibleo occludingo not-occludingo only-toucheso collision-freeo drivableo)

;; Term -> Boolean: no logic variable anywhere inside.
(define (ground? t)
  (cond
    ((%mk-var? t) #f)
    ((pair? t) (and (ground? (car t)) (ground? (cdr t))))
    (else #t)))

;; How a term reads in an error message: fresh variables print as _.
(define (describe t)
  (if (%mk-var? t) "a fresh variable" (value->string (%strip-vars t))))

;; A top-level function, not an inner define: Steel 0.8.3 never frees a recursive inner
;; closure.
(define (%strip-vars t)
  (cond ((%mk-var? t) '_) ((pair? t) (cons (%strip-vars (car t)) (%strip-vars (cdr t)))) (else t)))

(define (mode-error relation message)
  (raise-error (string-append relation ": " message)))

(define (need-world relation w)
  (cond
    ((%mk-var? w)
     (mode-error relation
       "the world W must be bound to a world (e.g. (kitchen-world)); a relation over the physics world cannot invent one"))
    ((not (world? w))
     (mode-error relation
       (string-append "W must be a world, got " (describe w))))
    (else w)))

(define (need-ground relation what t)
  (if (ground? t)
      t
      (mode-error relation (string-append what " must be bound, got " (describe t)))))

;; Walks every term in the state's substitution.
(define (walked st t) (walk* t (%mk-state-S st)))

;; objecto: W bound; O bound (succeeds when W has an object of that name) or fresh (one
;; answer per object, in world order).
(define (objecto w o)
  (lambda (st)
    (let ((w (need-world "objecto" (walked st w)))
          (o (walked st o)))
      (cond
        ((%mk-var? o) (%mk-disj-list st (list o) (map list (object-names w))))
        ((and (symbol? o) (object? w o)) st)
        (else #f)))))

;; typeo: W bound; T bound, a type or a class (see object-classes). O bound (its type or
;; link class is T or a kind of T) or fresh (each object of that kind in world order, then
;; each link of that class).
(define (typeo w o t)
  (lambda (st)
    (let ((w (need-world "typeo" (walked st w)))
          (o (walked st o))
          (t (walked st t)))
      (cond
        ((%mk-var? t) (mode-error "typeo" "the type T must be bound, e.g. 'cup"))
        ((not (class? w t)) #f)
        ((%mk-var? o)
         (%mk-disj-list st (list o)
                        (map list (append (filter (lambda (x) (is-a? w x t)) (object-names w))
                                          (links-of-class w t)))))
        ((and (symbol? o) (is-a? w o t)) st)
        (else #f)))))

;; insideo: W bound; C bound, a container link (see containers). O bound (it is inside C)
;; or fresh (each object inside C, in world order).
(define (insideo w o c)
  (lambda (st)
    (let ((w (need-world "insideo" (walked st w)))
          (o (walked st o))
          (c (walked st c)))
      (cond
        ((%mk-var? c) (mode-error "insideo" "the container C must be bound, e.g. 'sink_area_left_upper_drawer_main"))
        ((%mk-var? o) (%mk-disj-list st (list o) (map list (contents w c))))
        ((symbol? o) (if (inside? w o c) st #f))
        (else #f)))))

;; poseo: W bound; O bound (P unified with its pose) or fresh (one answer per object).
(define (poseo w o p)
  (lambda (st)
    (let ((w (need-world "poseo" (walked st w)))
          (o (walked st o)))
      (if (%mk-var? o)
          (%mk-disj-list st (list o p)
                         (map (lambda (n) (list n (pose w n))) (object-names w)))
          ((== p (pose w o)) st)))))

;; assert-poseo: W, O and P bound; W2 is W with O moved to P.
(define (assert-poseo w o p w2)
  (lambda (st)
    (let* ((w (need-world "assert-poseo" (walked st w)))
           (o (need-ground "assert-poseo" "the object O" (walked st o)))
           (p (walked st p)))
      (if (ground? p)
          ((== w2 (assert-pose w o p)) st)
          (mode-error "assert-poseo"
            (string-append "the pose P must be bound, got " (describe p)
                           "; generate candidate poses with pose-ono first"))))))

;; similar-worldo: at least one world bound. Both bound: same objects at the same poses.
;; One bound: the other is (a copy of) it.
(define (similar-worldo w1 w2)
  (lambda (st)
    (let ((a (walked st w1)) (b (walked st w2)))
      (cond
        ((and (%mk-var? a) (%mk-var? b))
         (mode-error "similar-worldo" "at least one of the worlds W1, W2 must be bound"))
        ((%mk-var? a) ((== a (world-copy (need-world "similar-worldo" b))) st))
        ((%mk-var? b) ((== b (world-copy (need-world "similar-worldo" a))) st))
        ((similar-world? (need-world "similar-worldo" a) (need-world "similar-worldo" b)) st)
        (else #f)))))

;; contacto: W bound; both objects bound (a collision check), one bound (one answer per
;; object touching it) or none (one answer per ordered touching pair).
(define (contacto w a b)
  (lambda (st)
    (let ((w (need-world "contacto" (walked st w)))
          (a (walked st a))
          (b (walked st b)))
      (cond
        ((and (ground? a) (ground? b)) (if (contact? w a b) st #f))
        ((ground? a) (%mk-disj-list st (list b) (map list (contacts w a))))
        ((ground? b) (%mk-disj-list st (list a) (map list (contacts w b))))
        (else
          (%mk-disj-list st (list a b)
            (apply append
                   (map (lambda (pr) (list pr (list (cadr pr) (car pr))))
                        (contact-pairs w)))))))))

;; stableo: W bound; O bound (does it stay put?) or fresh (one answer per stable object).
(define (stableo w o)
  (lambda (st)
    (let ((w (need-world "stableo" (walked st w)))
          (o (walked st o)))
      (cond
        ((%mk-var? o) (%mk-disj-list st (list o) (map list (stable-objects w))))
        ((stable? w o) st)
        (else #f)))))

;; world-stableo: W bound; nothing moves.
(define (world-stableo w)
  (lambda (st)
    (if (world-stable? (need-world "world-stableo" (walked st w))) st #f)))

;; pose-ono: the paper's randomPoseOn. W, the support and the object bound. P fresh: an
;; infinite stream of poses drawn from the support's `on` costmap (its top surface, shrunk
;; so the object's footprint stays on it) by a seeded sampler (the session's next seed).
;; P bound: succeeds when P is on that surface.
(define (pose-ono w support obj p)
  (lambda (st)
    (let ((w (need-world "pose-ono" (walked st w)))
          (support (need-ground "pose-ono" "the support" (walked st support)))
          (obj (need-ground "pose-ono" "the object" (walked st obj)))
          (p (walked st p)))
      (if (ground? p)
          (if (pose-on? w support obj p) st #f)
          (sample-stream st p (make-costmap-sampler
                                (make-costmap w (placing obj) (on support))
                                (next-seed!)))))))

;; costmap-poseo: the costmap CM bound (from make-costmap). P fresh: an infinite stream of
;; poses drawn from the costmap's distribution (a seeded sampler: the given seed, else the
;; session's next seed). P bound: succeeds when P's (x y) lies where the costmap is > 0.
(define (costmap-poseo cm p . seed)
  (lambda (st)
    (let ((cm (walked st cm))
          (p (walked st p)))
      (cond
        ((not (costmap? cm))
         (mode-error "costmap-poseo"
           (string-append "the costmap CM must be bound to a costmap from make-costmap, got "
                          (describe cm))))
        ((ground? p) (if (costmap-covers? cm p) st #f))
        (else (sample-stream st p (make-costmap-sampler cm (if (pair? seed) (car seed) (next-seed!)))))))))

;; State, Term, Sampler -> SearchStream: one answer per drawn pose, lazily, forever.
(define (sample-stream st p sampler)
  (let ((st2 ((== p (sampler-next! sampler)) st)))
    (if st2
        (cons st2 (suspend (sample-stream st p sampler)))
        (suspend (sample-stream st p sampler)))))

;; ---------------------------------------------------------------------------
;; Robots. W and the robot R must be bound; the paper binds R and lets O be fresh.

(define (need-robot relation w r)
  (cond
    ((%mk-var? r) (mode-error relation "the robot R must be bound, e.g. 'pr2"))
    ((not (robot? w r))
     (mode-error relation (string-append (describe r) " is not a robot in this world")))
    (else r)))

;; Objects a robot might reach: every object that is not articulated.
(define (graspable-objects w)
  (filter (lambda (o) (not (robot? w o))) (object-names w)))

;; link-poseo: W, R bound; the link bound (P unified with its pose) or fresh (each link).
(define (link-poseo w r link p)
  (lambda (st)
    (let* ((w (need-world "link-poseo" (walked st w)))
           (r (need-robot "link-poseo" w (walked st r)))
           (link (walked st link)))
      (if (%mk-var? link)
          (%mk-disj-list st (list link p)
                         (map (lambda (l) (list l (link-pose w r l))) (link-names w r)))
          ((== p (link-pose w r link)) st)))))

;; reachableo: W, R bound; O bound (can an arm take it?) or fresh (each reachable object).
(define (reachableo w r o)
  (lambda (st)
    (let* ((w (need-world "reachableo" (walked st w)))
           (r (need-robot "reachableo" w (walked st r)))
           (o (walked st o)))
      (if (%mk-var? o)
          (%mk-disj-list st (list o)
                         (map list (filter (lambda (x) (reachable? w r x)) (graspable-objects w))))
          (if (reachable? w r o) st #f)))))

;; pickableo: W, R, O bound: a free arm of R takes O with its pick motions free.
(define (pickableo w r o)
  (lambda (st)
    (let* ((w (need-world "pickableo" (walked st w)))
           (r (need-robot "pickableo" w (walked st r)))
           (o (walked st o)))
      (when (%mk-var? o) (mode-error "pickableo" "the object O must be bound"))
      (if (pickable? w r o) st #f))))

;; openso: W, R, C (a container), T (its joint's target) bound, the arm S bound or #f (any
;; free arm): the robot's hand moves C to T from where the robot stands (opens?).
(define (openso w r c t s)
  (lambda (st)
    (let* ((w (need-world "openso" (walked st w)))
           (r (need-robot "openso" w (walked st r)))
           (c (walked st c))
           (t (walked st t))
           (s (walked st s)))
      (when (or (%mk-var? c) (%mk-var? t) (%mk-var? s))
        (mode-error "openso" "the container C, the target T and the arm S must be bound"))
      (if (opens? w r c t s) st #f))))

;; reachable-armo: W, R bound; O bound or fresh; the arm S bound or fresh.
(define (reachable-armo w r o s)
  (lambda (st)
    (let* ((w (need-world "reachable-armo" (walked st w)))
           (r (need-robot "reachable-armo" w (walked st r)))
           (o (walked st o))
           (objects (if (%mk-var? o) (graspable-objects w) (list o))))
      (%mk-disj-list st (list o s)
        (apply append
               (map (lambda (x) (map (lambda (arm) (list x arm)) (reachable-arms w r x)))
                    objects))))))

;; blockingo: W, R bound; O bound or fresh; B is the list of what might block a grasp.
(define (blockingo w r o b)
  (lambda (st)
    (let* ((w (need-world "blockingo" (walked st w)))
           (r (need-robot "blockingo" w (walked st r)))
           (o (walked st o))
           (objects (if (%mk-var? o) (graspable-objects w) (list o))))
      (%mk-disj-list st (list o b)
        (map (lambda (x) (list x (blocking w r x))) objects)))))

;; not-blockingo: W, R, O and X bound: X blocks no grasp of O (X is not in (blocking W R O)).
(define (not-blockingo w r o x)
  (lambda (st)
    (let* ((w (need-world "not-blockingo" (walked st w)))
           (r (need-robot "not-blockingo" w (walked st r)))
           (o (need-ground "not-blockingo" "the object O" (walked st o)))
           (x (need-ground "not-blockingo" "the object X" (walked st x))))
      (if (member x (blocking w r o)) #f st))))

;; collision-freeo: W and O bound: O collides with nothing (`collisions`: it touches nothing
;; but what it stands on), the test navigating applies to a robot's goal.
(define (collision-freeo w o)
  (lambda (st)
    (let* ((w (need-world "collision-freeo" (walked st w)))
           (o (need-ground "collision-freeo" "the object O" (walked st o))))
      (if (null? (collisions w o)) st #f))))

;; drivableo: W, R and START bound: R's base can drive from START to where it stands in W,
;; with what it holds (`base-path`), the path navigating drives.
(define (drivableo w r start)
  (lambda (st)
    (let* ((w (need-world "drivableo" (walked st w)))
           (r (need-robot "drivableo" w (walked st r)))
           (start (need-ground "drivableo" "the pose START" (walked st start))))
      (when (not (pose? start))
        (mode-error "drivableo" (string-append "START must be a pose such as (make-pose 0.5 0.6 0), got "
                                                (describe start))))
      (if (equal? (car (base-path (assert-pose w r start) r (pose w r))) 'path) st #f))))

;; only-toucheso: W, O and the list ALLOWED bound: O touches nothing but what ALLOWED names.
(define (only-toucheso w o allowed)
  (lambda (st)
    (let* ((w (need-world "only-toucheso" (walked st w)))
           (o (need-ground "only-toucheso" "the object O" (walked st o)))
           (allowed (need-ground "only-toucheso" "the list ALLOWED" (walked st allowed))))
      (if (%all-in? (contacts w o) allowed) st #f))))

(define (%all-in? xs allowed)
  (cond ((null? xs) #t)
        ((member (car xs) allowed) (%all-in? (cdr xs) allowed))
        (else #f)))

;; on-topo: W bound; O stands on S (stands-on?). Both bound (a check), or either fresh
;; (contacto's answers that stand: each object on S, each thing O stands on).
(define (on-topo w o s)
  (fresh ()
    (contacto w o s)
    (lambda (st)
      (let ((w (need-world "on-topo" (walked st w))))
        (if (stands-on? w (walked st o) (walked st s)) st #f)))))

;; ---------------------------------------------------------------------------
;; Visibility. W and the camera must be bound: generating a camera pose from which
;; something is visible needs sampling in at least five dimensions (the paper, III-B).

(define (need-camera relation c)
  (if (%mk-var? c)
      (mode-error relation
        "the camera must be bound (a camera or an optical-frame pose): generating camera poses needs sampling the robot's base and head joints, which this relation does not do")
      c))

;; visibleo: W and the camera bound; O bound (is it visible?) or fresh (each visible object).
(define (visibleo w cam o)
  (lambda (st)
    (let* ((w (need-world "visibleo" (walked st w)))
           (cam (need-camera "visibleo" (walked st cam)))
           (o (walked st o)))
      (if (%mk-var? o)
          (%mk-disj-list st (list o) (map list (visible-objects w cam)))
          (if (visible? w cam o) st #f)))))

;; not-occludingo: W, the camera, O and X bound: X does not hide any of O (X is not among
;; its occluders).
(define (not-occludingo w cam o x)
  (lambda (st)
    (let* ((w (need-world "not-occludingo" (walked st w)))
           (cam (need-camera "not-occludingo" (walked st cam)))
           (o (need-ground "not-occludingo" "the object O" (walked st o)))
           (x (need-ground "not-occludingo" "the object X" (walked st x))))
      (if (member x (occluders w cam o)) #f st))))

;; occludingo: W and the camera bound; O2 occludes O1. Both bound (a check), O2 fresh (each
;; occluder of O1), O1 fresh (each object with its occluders).
(define (occludingo w cam o1 o2)
  (lambda (st)
    (let* ((w (need-world "occludingo" (walked st w)))
           (cam (need-camera "occludingo" (walked st cam)))
           (o1 (walked st o1))
           (o2 (walked st o2))
           (targets (if (%mk-var? o1) (object-names w) (list o1))))
      (%mk-disj-list st (list o1 o2)
        (apply append
               (map (lambda (t) (map (lambda (x) (list t x)) (occluders w cam t)))
                    targets))))))
