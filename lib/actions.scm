;; spatula/actions: what each action does in projection and how it fails. `perform`
;; (spatula/plans) checks an action against `%actions` (handler, keys needed and allowed,
;; value checks) and runs its handler, which changes the belief world as the real action
;; would, and fails as it would.

(require "spatula/failures")
(require "spatula/designators")
(require "spatula/trace")
(require-builtin spatula/base)
(require-builtin spatula/projection)
(require-builtin spatula/world)
(require-builtin spatula/physics)
(require-builtin spatula/robot)
(require-builtin spatula/render)
(require-builtin spatula/costmap)
(require-builtin spatula/designator-core)

(provide held-objects %perform-action %robot-of %check-action)

;; What a robot holds is part of the world: picking up attaches the object to the arm that
;; took it (`attach` with the arm), so it moves with the base, and what stands on it (a
;; tray's mugs) to it. Putting down detaches them.
(define (held-objects) (%held-in (current-world)))
(define (%held-in w) (filter (lambda (o) (%hand w o)) (object-names w)))

;; (robot arm) holding o, directly or under what o stands on; #f when no hand holds it.
(define (%hand w o)
  (let ((h (holder w o)))
    (cond ((not h) #f)
          ((holding-arm w o) (list h (holding-arm w o)))
          (else (%hand w h)))))

;; What `robot` holds in its hands (not what stands on those): ((object arm) ...).
(define (%in-hands w robot)
  (map (lambda (o) (list o (holding-arm w o)))
       (filter (lambda (o) (and (equal? (holder w o) robot) (holding-arm w o))) (object-names w))))

(define (%robot-of w action)
  (let ((r (designator-get action 'robot)))
    (or r (let ((rs (filter (lambda (o) (and (robot? w o) (pair? (robot-arms w o))))
                            (object-names w))))
            (if (null? rs)
                (fail-with 'plan-failure action "no robot with arms in the world; add one with assert-urdf")
                (car rs))))))

(define (param action key)
  (let ((v (designator-get action key)))
    (if (designator? v) (reference v (current-world)) v)))

(define (describe-pose p)
  (let ((xyz (car p)))
    (string-append "(" (fixed3 (car xyz)) " " (fixed3 (cadr xyz)) " " (fixed3 (caddr xyz)) ")")))

;; x with three decimals: -0.362, 1.000.
(define (fixed3 x)
  (let* ((m (inexact->exact (round (* (abs x) 1000))))
         (whole (quotient m 1000))
         (frac (remainder m 1000))
         (digits (number->string frac))
         (pad (cond ((< frac 10) "00") ((< frac 100) "0") (else ""))))
    (string-append (if (and (< x 0) (> m 0)) "-" "") (number->string whole) "." pad digits)))

(define (describe-search d)
  (let ((r (designator-rejections d)))
    (string-append (number->string (designator-tried d)) " samples"
                   (if (null? r)
                       ""
                       (string-append ", turned down: " (join-strings
                         (map (lambda (x) (string-append (number->string (cadr x)) " " (car x))) r)
                         ", "))))))

(define (join-strings xs sep)
  (cond ((null? xs) "")
        ((null? (cdr xs)) (car xs))
        (else (string-append (car xs) sep (join-strings (cdr xs) sep)))))

;; Resolves a location parameter, tracing the decision.
(define (location-of action key)
  (let ((v (designator-get action key)))
    (cond
      ((designator? v)
       (let ((p (reference v (current-world))))
         (%trace! "    " (designator-description v))
         (%trace! "      -> " (describe-pose p) " after " (describe-search v))
         p))
      ((pose? v) v)
      ((symbol? v) (pose (current-world) v))
      (else (raise-error (string-append "perform: (" (symbol->string key)
                                        " ...) takes a location designator, a pose or an object's name, got "
                                        (value->string v)))))))

(define (%attach-all w xs holder)
  (if (null? xs) w (%attach-all (attach w (car xs) holder) (cdr xs) holder)))
(define (%detach-all w xs)
  (if (null? xs) w (%detach-all (detach w (car xs)) (cdr xs))))

;; What stands on a held object o (attached to it), and on those.
(define (held-load o) (attached (current-world) o))

(define (holding? o) (and (object? (current-world) o) (%hand (current-world) o) #t))

(define (without w names)
  (if (null? names) w (without (retract-object w (car names)) (cdr names))))

(define (lift p dz)
  (let ((xyz (car p)))
    (list (list (car xyz) (cadr xyz) (+ (caddr xyz) dz)) (cadr p))))

;; The objects standing on o (a tray's load), which are carried with it.
(define (load-of w o)
  (filter (lambda (x) (and (not (equal? x o)) (not (robot? w x)) (stands-on? w x o)))
          (contacts w o)))

;; The action types: each one's name, what performs it, the keys it needs, the keys it may
;; have besides (`robot` for all) and, for some, a check of their values against the robot.
;; Both the dispatch and the check read this table.
(define %actions
  (list (list 'navigating (lambda (a) (navigate a)) '(location) '())
        (list 'looking-at (lambda (a) (look-at-action a)) '(target) '())
        (list 'picking-up (lambda (a) (pick-up a)) '(object) '(arm grasp) (lambda (w a) (%check-grasp w a)))
        (list 'putting-down (lambda (a) (put-down a)) '(object location) '(arm) (lambda (w a) (%check-arm w a)))
        (list 'placing (lambda (a) (put-down a)) '(object location) '(arm) (lambda (w a) (%check-arm w a)))
        (list 'pouring (lambda (a) (pour a)) '(object target) '())
        (list 'flipping (lambda (a) (flip a)) '(object) '(tool))
        (list 'turning (lambda (a) (turn a)) '(object) '(angle))
        (list 'park-arms (lambda (a) (park-arms a)) '() '(arm) (lambda (w a) (%check-arm w a)))
        (list 'moving-torso (lambda (a) (move-torso a)) '(position) '() (lambda (w a) (%check-torso w a)))
        (list 'opening (lambda (a) (open-container a #f)) '(object) '(distance angle arm) (lambda (w a) (%check-opening w a)))
        (list 'closing (lambda (a) (open-container a #t)) '(object) '(arm) (lambda (w a) (%check-arm w a)))
        (list 'opening-gripper (lambda (a) (gripper-action a 'open)) '() '(arm) (lambda (w a) (%check-arm w a)))
        (list 'closing-gripper (lambda (a) (gripper-action a 'closed)) '() '(arm) (lambda (w a) (%check-arm w a)))))

(define (%action-entry type) (assoc type %actions))

(define (%keys-text keys)
  (join-strings (map (lambda (k) (string-append "(" (symbol->string k) " ...)")) keys) " "))

;; An unknown type, a missing key or a key the type does not take is an error naming it and
;; what the type takes.
(define (%check-action action)
  (let* ((type (designator-get action 'type))
         (entry (%action-entry type)))
    (when (not entry)
      (raise-error (string-append "perform: unknown action type " (value->string type) "; known: "
                                  (join-strings (map (lambda (e) (symbol->string (car e))) %actions) ", "))))
    (let* ((needs (caddr entry))
           (may (cadddr entry))
           (keys (map car (designator-properties action)))
           (missing (filter (lambda (k) (not (member k keys))) needs))
           (extra (filter (lambda (k) (not (or (member k needs) (member k may) (member k '(type robot)))))
                          keys))
           (takes (string-append "a " (symbol->string type) " action takes " (%keys-text needs)
                                 (if (null? may) "" (string-append ", optionally " (%keys-text may)))
                                 " and (robot ...)")))
      (when (pair? missing)
        (raise-error (string-append "perform: " (designator-description action) " needs "
                                    (%keys-text missing) "; " takes)))
      (when (pair? extra)
        (raise-error (string-append "perform: " (designator-description action) ": "
                                    (%keys-text extra) " is not a key of " (symbol->string type)
                                    "; " takes)))
      (when (pair? (cddddr entry))
        ((car (cddddr entry)) (current-world) action)))))

;; The value checks: an arm the robot has, a grasp spatula knows, a torso position within
;; the joint's limits. Each raises an error naming the value and what is accepted.
(define (%check-arm w action)
  (let ((arm (designator-get action 'arm)))
    (when arm
      (let* ((robot (%robot-of w action)) (arms (robot-arms w robot)))
        (when (not (member arm arms))
          (raise-error (string-append "perform: robot " (value->string robot) " has no arm "
                                      (value->string arm) "; arms: " (value->string arms))))))))

(define %grasps '(side top front back left right))
(define (%check-grasp w action)
  (%check-arm w action)
  (let ((grasp (designator-get action 'grasp)))
    (when (and grasp (not (member grasp %grasps)))
      (raise-error (string-append "perform: unknown grasp " (value->string grasp) "; known: "
                                  (join-strings (map symbol->string %grasps) ", "))))))

(define (%check-torso w action)
  (let* ((robot (%robot-of w action))
         (torso (%description-field w robot 'torso)))
    (when (or (not torso) (null? (cdr torso)))
      (raise-error (string-append "perform: moving-torso: " (value->string robot)
                                  " has no torso joint; its description names none (torso joint)")))
    (let* ((joint (cadr torso))
           (limits (joint-limits w robot joint))
           (position (designator-get action 'position)))
      (when (and (number? position) limits
                 (not (and (>= position (car limits)) (<= position (cadr limits)))))
        (raise-error (string-append "perform: moving-torso: position " (value->string position)
                                    " is outside " (value->string joint) "'s limits ["
                                    (value->string (car limits)) ", " (value->string (cadr limits))
                                    "]; give high, low or a value between them"))))))

(define (%perform-action action)
  ((cadr (%action-entry (designator-get action 'type))) action))

;; "no object `cup1` in the world; did you mean cup-1?"
(define (%no-object w o what)
  (let ((close (if (symbol? o) (similar-names w o) '())))
    (string-append "no object `" (value->string o) "` " what
                   (if (null? close) ""
                       (string-append "; did you mean " (join-strings (map symbol->string close) ", ") "?")))))

;; What the robot's description says: its base (mobile or fixed), whether it has a camera.
(define (%description-field w robot key) (assoc key (cdr (robot-description w robot))))
(define (%fixed-base? w robot) (equal? (cadr (%description-field w robot 'base)) 'fixed))
(define (%camera? w robot) (if (%description-field w robot 'camera) #t #f))

;; Drives the base along a path to the location; what the robot holds rides along (it is
;; attached to the robot). The goal must touch nothing and the path must be free: the two
;; tests a (to reach) or (to see) location applies to its candidates, with the same code.
(define (navigate action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (_ (when (%fixed-base? w robot)
              (fail-with 'navigation-failure action
                (string-append (value->string robot) " has a fixed base: it cannot navigate; it works from where it stands"))))
         (p (location-of action 'location))
         (w2 (assert-pose w robot p)))
    (let ((hit (collisions w2 robot)))
      (when (pair? hit)
        (fail-with 'navigation-failure action
          (string-append "the robot would collide with " (value->string hit)))))
    (let ((route (base-path w robot p)))
      (when (equal? (car route) 'blocked)
        (fail-with 'navigation-failure action (caddr route)))
      (set-current-world! w2)
      (%trace! "    " robot " at " (describe-pose p) ", " (fixed3 (cadr route)) " m driven")
      (%path-picture! w (caddr route))
      p)))

;; Turns the head (the description's head joints) so the camera points at the target; a
;; robot whose camera cannot turn (a Panda's on a tripod) checks that it sees the target.
(define (look-at-action action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (target (param action 'target)))
    (if (pose? target)
        (look-at-point w robot target)
        (look-at-object w robot target action))))

;; A pose as the target: the camera turns onto its position (several things to keep in
;; view, a place between them).
(define (look-at-point w robot p)
  (when (not (robot-can-look? w robot))
    (raise-error (string-append "perform: looking-at a pose needs a robot that turns its camera; "
                                (value->string robot) " cannot")))
  (set-current-world! (look-at w robot (car p)))
  (%trace! "    looking at " (describe-pose p))
  p)

(define (look-at-object w robot target action)
  (begin
    (when (not (object? w target))
      (fail-with 'object-not-found action
        (%no-object w target "to look at")))
    (when (not (%camera? w robot))
      (fail-with 'object-not-visible action
        (string-append (value->string robot) " has no camera to look at " (value->string target) " with")))
    (if (robot-can-look? w robot)
        (set-current-world! (look-at w robot target))
        (when (not (visible? w (robot-camera w robot) target))
          (fail-with 'object-not-visible action
            (string-append (value->string target) " is not visible from " (value->string robot)
                           "'s camera, which cannot turn"))))
    (%trace! "    looking at " target)
    target))

(define (pick-up action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (o (param action 'object))
         (d (designator-get action 'object)))
    (when (not (object? w o))
      (fail-with 'object-not-found (if (designator? d) d action)
        (%no-object w o "in the world")))
    (when (holding? o)
      (fail-with 'manipulation-failure action (string-append "already holding " (value->string o))))
    ;; What stands on it (a tray's load) does not hide it from the robot. A robot without
    ;; a camera is told where things are.
    (when (and (%camera? w robot)
               (not (visible? (without w (load-of w o)) (robot-camera w robot) o)))
      (fail-with 'object-not-visible (if (designator? d) d action)
        (string-append (value->string o) " is not visible from " (value->string robot) "'s camera"
                       (if (robot-can-look? w robot) "; look at it first" ""))))
    (let* ((wanted (designator-get action 'arm))
           (grasp (designator-get action 'grasp))
           (busy (map cadr (%in-hands w robot)))
           (arms (filter (lambda (a) (not (member a busy))) (%arms-reaching w robot o grasp)))
           (arms (cond ((not wanted) arms)
                       ((member wanted arms) (list wanted))
                       (else '())))
           (load (load-of w o)))
      (when (null? arms)
        (fail-with 'object-not-reachable (if (designator? d) d action)
          (string-append (value->string o) " is out of reach of "
                         (if wanted (string-append "the " (value->string wanted) " arm") "every free arm")
                         " of " (value->string robot)
                         (if grasp (string-append " with a " (value->string grasp) " grasp") "")
                         (if (null? busy) "" (string-append " (holding " (value->string (held-objects)) ")")))))
      ;; The first arm and grasp whose approach, lift and retreat are free.
      (let* ((choice (%free-pick w robot arms o grasp load #f))
             (arm (car choice))
             (kind (cadr choice)))
        (when (not arm)
          (fail-with 'manipulation-failure (if (designator? d) d action)
            (string-append "cannot pick up " (value->string o) ": "
                           (or (caddr choice) "no grasp of the free arms reaches it"))))
        ;; The load is attached to the object and the object to the robot: the load rides
        ;; on it wherever it goes, and both with the base.
        (let* ((loaded (%attach-all w load o))
               (carried (if (%fixed-base? w robot)
                            (%lift-in-hand loaded robot arm o kind)
                            (%carry-beside loaded robot arm o)))
               (lifted (attach (car carried) o robot arm)))
          (set-current-world! lifted)
          (%trace! "    " o " in the " arm " gripper" (if grasp (string-append " (" (value->string grasp) " grasp)") "")
                  (if (null? load) "" (string-append ", carrying " (value->string load))))
          arm)))))

;; Of `arms` (each reaching o), the first with a grasp (`grasp`, or any the arm reaches o
;; with, in its description's order) whose pick motions are free: (arm grasp #f), else
;; (#f #f why) with why the first arm's first grasp's failure.
(define (%free-pick w robot arms o grasp load why)
  (if (null? arms)
      (list #f #f why)
      (let ((kind (%free-grasp w robot (car arms) o
                               (if grasp (list grasp) (suited-grasps w robot (car arms) o)) load)))
        (if (symbol? kind)
            (list (car arms) kind #f)
            (%free-pick w robot (cdr arms) o grasp load (or why kind))))))

;; The first of `kinds` the arm reaches o with and whose motions are free; else a sentence
;; saying why the first that reaches is not (#f when none reaches).
(define (%free-grasp w robot arm o kinds load)
  (if (null? kinds)
      #f
      (let ((m (and (grasp-of w robot o arm (car kinds))
                    (pick-motion w robot arm o (car kinds) load))))
        (cond ((not m) (%free-grasp w robot arm o (cdr kinds) load))
              ((equal? (car m) 'done) (car kinds))
              (else (let ((later (%free-grasp w robot arm o (cdr kinds) load)))
                      (if (symbol? later)
                          later
                          (string-append "the " (value->string arm) " arm's " (value->string (car kinds))
                                         " grasp: " (cadddr m)))))))))

(define (%arm-grasps w robot arm)
  (let ((entry (assoc 'grasps (cddr (%arm-description w robot arm)))))
    (if entry (cdr entry) '(side))))

;; The arms that reach o: with any of their grasps, or with `grasp` when one is asked for.
(define (%arms-reaching w robot o grasp)
  (if grasp
      (filter (lambda (a) (grasp-of w robot o a grasp)) (robot-arms w robot))
      (reachable-arms w robot o)))

;; The gripper of `arm` closed, when the arm has one.
(define (%close-gripper w robot arm)
  (if (null? (%gripper-of w robot arm)) w (set-gripper w robot arm 'closed)))
(define (%open-gripper w robot arm)
  (if (null? (%gripper-of w robot arm)) w (set-gripper w robot arm 'open)))
(define (%gripper-of w robot arm)
  (let ((entry (assoc 'gripper (cddr (%arm-description w robot arm)))))
    (if entry (cdr entry) '())))
(define (%arm-description w robot arm)
  (car (filter (lambda (c) (and (equal? (car c) 'arm) (equal? (cadr c) arm)))
               (cdr (robot-description w robot)))))

;; A mobile robot carries what it picked up beside it, on the arm's side, out of its view,
;; above counter height, the grasp kept: (world object-pose).
(define (%carry-beside w robot arm o)
  (let* ((before (pose w o))
         (side (if (equal? arm 'right) -0.5 0.5))
         (carried (pose-compose (pose w robot)
                    (list (list 0.2 side (+ 1.0 (- (caddr (car before)) (caddr (car (object-bounds w o))))))
                          (cadr (pose-relative (pose w robot) before)))))
         (closed (%close-gripper w robot arm)))
    (list (assert-pose closed o carried) carried)))

;; A fixed arm takes the object where it is (its joints at the grasp, the gripper closed on
;; it) and lifts it in its hand to the park pose: (world object-pose).
(define (%lift-in-hand w robot arm o grasp)
  (let* ((g (grasp-of w robot o arm grasp))
         (at-object (set-joint-state w robot (cadddr g)))
         (in-hand (pose-relative (caddr g) (pose w o)))
         (parked (park (%close-gripper at-object robot arm) robot))
         (carried (pose-compose (tool-pose parked robot arm) in-hand)))
    (list (assert-pose parked o carried) carried)))

(define (put-down action)
  (let* ((w (current-world))
         (o (param action 'object)))
    (when (not (holding? o))
      (fail-with 'manipulation-failure action
        (string-append "not holding " (value->string o) "; pick it up first")))
    (let ((wanted (designator-get action 'arm)))
      (when (and wanted (not (equal? wanted (%holding-arm o))))
        (fail-with 'manipulation-failure action
          (string-append (value->string o) " is in the " (value->string (%holding-arm o))
                         " gripper, not the " (value->string wanted)))))
    (let* ((load (held-load o))
           (p (location-of action 'location))
           (w1 (%reach-to-place w (%holder o) (%holding-arm o) o p action))
           ;; The load, attached to it, keeps its place on it.
           (w2 (assert-pose w1 o p)))
      (when (not (stable? w2 o))
        (fail-with 'manipulation-failure action
          (string-append (value->string o) " would not stay at " (describe-pose p))))
      (set-current-world! (%detach-all w2 (cons o load)))
      (%trace! "    " o " down at " (describe-pose p))
      p)))

;; The robot and arm holding o (held: `holding?`).
(define (%holder o) (car (%hand (current-world) o)))
(define (%holding-arm o) (cadr (%hand (current-world) o)))

;; Putting o down at p needs the arm holding it to reach there: IK to a grasp of o standing
;; at p, as `reachable?` does (its grasps, tolerances and collision checks), and a free way
;; down and back with that grasp (`place-motion`). A fixed arm then puts it down (its joints
;; at that grasp, the gripper opened) and parks; a mobile robot's arms stay as they are in
;; the projection.
(define (%reach-to-place w robot arm o p action)
  (let* ((there (assert-pose w o p))
         ;; The grasps that suit o (its class's, else the arm's), as `in-reach` asks any of
         ;; the arm's (the grasp it was picked up with is not kept: a regrasp is free in
         ;; projection).
         (kinds (suited-grasps w robot arm o))
         (reaching (filter (lambda (k) (grasp-of there robot o arm k)) kinds)))
    (when (null? reaching)
      (fail-with 'manipulation-failure action
        (%out-of-reach there robot arm o p (string-append "put " (value->string o) " at " (describe-pose p)))))
    ;; The hand lowers it onto the place with the first of them whose way down and back is
    ;; free, lets go and pulls back.
    (let ((found (%free-place w there robot arm o p reaching #f)))
      (when (not (car found))
        (fail-with 'manipulation-failure action
          (string-append "cannot put " (value->string o) " down at " (describe-pose p) ": " (cadr found))))
      (if (%fixed-base? w robot)
          (park (%open-gripper (set-joint-state w robot (cadddr (car found))) robot arm) robot)
          w))))

;; (grasp-of's answer #f) for the first of `kinds` whose place motion is free, else
;; (#f why) with the first one's failure.
(define (%free-place w there robot arm o p kinds why)
  (if (null? kinds)
      (list #f why)
      (let ((m (place-motion w robot arm o p (car kinds))))
        (if (equal? (car m) 'failed)
            (%free-place w there robot arm o p (cdr kinds)
                         (or why (string-append "the " (value->string arm) " arm's "
                                                (value->string (car kinds)) " grasp: " (cadddr m))))
            (list (grasp-of there robot o arm (car kinds)) #f)))))

;; "the left arm of pr2 cannot put bowl-2 at (1.196 0.770 0.900): out of reach from where
;; it stands at (0.154 -1.543 0.000), 2.694 m away; the closest grasp misses by 1.805 m"
(define (%out-of-reach w robot arm o p doing)
  (let* ((base (pose w robot))
         (rows (filter (lambda (r) (equal? (car r) arm)) (reach-report w robot o)))
         (misses (map (lambda (r) (cadr (cadddr r))) rows))
         (closest (if (null? misses) #f (%least misses))))
    (string-append "the " (value->string arm) " arm of " (value->string robot) " cannot "
                   doing ": out of reach from where it stands at "
                   (describe-pose base) ", " (fixed3 (%horizontal-distance base p)) " m away"
                   (if closest
                       (string-append "; the closest grasp misses by " (fixed3 closest) " m")
                       ""))))

(define (%least xs) (%least-from (car xs) (cdr xs)))
(define (%least-from m xs)
  (cond ((null? xs) m)
        ((< (car xs) m) (%least-from (car xs) (cdr xs)))
        (else (%least-from m (cdr xs)))))

(define (%horizontal-distance a b)
  (let ((dx (- (car (car a)) (car (car b)))) (dy (- (cadr (car a)) (cadr (car b)))))
    (sqrt (+ (* dx dx) (* dy dy)))))

;; The arms (or `arm`) to their park posture: the description's park values of their joints
;; (the torso and head stay). What a fixed arm holds moves with its hand.
;; ---------------------------------------------------------------------------
;; Opening and closing containers: the hand on the handle while the joint moves
;; (opening-motion), what stands inside riding along. An opening goes (distance d) metres
;; for a drawer or (angle a) radians for a door from closed, by default all the way.

(define (%container-field info key) (cdr (assoc key (cdr info))))

(define (%check-opening w action)
  (%check-arm w action)
  (when (and (designator-get action 'distance) (designator-get action 'angle))
    (raise-error "perform: opening takes (distance ...) for a drawer or (angle ...) for a door, not both")))

;; The joint value an opening or closing moves to (opening-target: a value past the
;; joint's travel is an error naming it).
(define (%opening-target w info action closing)
  (if closing
      (car (%container-field info 'travel))
      (opening-target w (car info) (or (designator-get action 'distance) (designator-get action 'angle)))))

(define (open-container action closing)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (c (param action 'object))
         (info (container-info w c))
         (verb (if closing "close " "open "))
         (joint (car (%container-field info 'joint)))
         (env (car (%container-field info 'object))))
    (when (not joint)
      (fail-with 'container-opening-failure action
        (string-append "cannot " verb (value->string c) ": it has no joint that opens it")))
    (let* ((target (%opening-target w info action closing))
           (now (cdr (assoc joint (joint-state w env)))))
      (when (< (abs (- now target)) 0.000001)
        (fail-with 'container-opening-failure action
          (string-append (value->string c) " is " (if closing "closed" "open") " already ("
                         (value->string joint) " at " (fixed3 now) ")")))
      (let* ((wanted (designator-get action 'arm))
             (busy (map cadr (%in-hands w robot)))
             (arms (if wanted (list wanted) (filter (lambda (a) (not (member a busy))) (robot-arms w robot))))
             (done (%first-opening w robot arms c target #f)))
        (when (not (car done))
          (fail-with 'container-opening-failure action
            (string-append "cannot " verb (value->string c) ": "
                           (or (cadr done) "every arm of the robot is holding something"))))
        (set-current-world! (car done))
        (%trace! "    " (if closing "closed " "opened ") c " (" joint " at " (fixed3 target) ")")
        target))))

;; The world after the first of `arms` whose hand moves the container to `target`:
;; (world #f), else (#f why) with the first arm's reason.
(define (%first-opening w robot arms c target why)
  (if (null? arms)
      (list #f why)
      (let ((m (opening-motion w robot (car arms) c target)))
        (if (equal? (car m) 'done)
            (list (cadr m) #f)
            (%first-opening w robot (cdr arms) c target (or why (list-ref m 4)))))))

(define (park-arms action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (wanted (designator-get action 'arm))
         (arms (if wanted (list wanted) (robot-arms w robot)))
         (joints (%arm-joints w robot arms))
         (park-values (let ((p (%description-field w robot 'park))) (if p (cdr p) '())))
         (values (filter (lambda (jv) (member (car jv) joints)) park-values)))
    (when (null? values)
      (raise-error (string-append "perform: park-arms: the description of " (value->string robot)
                                  " has no park posture for " (value->string arms)
                                  "; add (park (joint value) ...) with set-robot-description")))
    (set-current-world!
      (%in-hand-follows w (set-joint-state w robot (map (lambda (jv) (cons (car jv) (cadr jv))) values))
                        robot))
    (%trace! "    parked " (value->string arms))
    arms))

(define (%arm-joints w robot arms)
  (if (null? arms)
      '()
      (append (cdr (assoc 'joints (cdr (arm-info w robot (car arms)))))
              (%arm-joints w robot (cdr arms)))))

;; After the arms of a fixed-base robot moved from `before` to `after`, what they hold moves
;; with their hands (a mobile robot carries things beside it, on its base).
(define (%in-hand-follows before after robot)
  (if (%fixed-base? before robot)
      (%follow-hands before after robot (%in-hands before robot))
      after))

(define (%follow-hands before after robot hs)
  (if (null? hs)
      after
      (let* ((o (car (car hs)))
             (arm (cadr (car hs)))
             (in-hand (pose-relative (tool-pose before robot arm) (pose before o)))
             (moved (assert-pose after o (pose-compose (tool-pose after robot arm) in-hand))))
        (%follow-hands before moved robot (cdr hs)))))

;; The torso (the description's torso joint) to (position high), (position low) or a value
;; within its limits (checked before the step: %check-torso).
(define (move-torso action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (torso (%description-field w robot 'torso))
         (joint (cadr torso))
         (limits (joint-limits w robot joint))
         (position (designator-get action 'position))
         (value (cond ((equal? position 'high) (cadr limits))
                      ((equal? position 'low) (car limits))
                      (else position))))
    (set-current-world! (%in-hand-follows w (set-joint-state w robot (list (cons joint value))) robot))
    (%trace! "    torso at " (fixed3 value))
    value))

;; Opens or closes the gripper of `arm` (of every arm with a gripper when none is named).
;; Opening a hand that holds something would drop it: a failure; put it down instead.
(define (gripper-action action state)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (wanted (designator-get action 'arm))
         (arms (if wanted
                   (list wanted)
                   (filter (lambda (a) (pair? (%gripper-of w robot a))) (robot-arms w robot))))
         (holding (filter (lambda (h) (member (cadr h) arms)) (%in-hands w robot))))
    (when (and (equal? state 'open) (pair? holding))
      (fail-with 'manipulation-failure action
        (string-append "opening the " (value->string (cadr (car holding))) " gripper would drop "
                       (value->string (car (car holding))) "; put it down instead")))
    (set-current-world! (%set-grippers w robot arms state))
    (%trace! "    " (value->string arms) " gripper " (if (equal? state 'open) "open" "closed"))
    arms))

(define (%set-grippers w robot arms state)
  (if (null? arms) w (%set-grippers (set-gripper w robot (car arms) state) robot (cdr arms) state)))

(define (pour action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (o (param action 'object))
         (target (param action 'target)))
    (when (not (holding? o))
      (fail-with 'manipulation-failure action
        (string-append "not holding " (value->string o) " to pour from")))
    ;; The hand holding it must hold it over the target (IK to a grasp of it at the pour
    ;; pose) and bring it down there without hitting anything (`pour-motion`).
    (let* ((arm (%holding-arm o))
           (at (pour-pose w o target))
           (over (assert-pose w o at))
           (g (grasp-of over robot o arm))
           (doing (string-append "pour " (value->string o) " onto " (value->string target))))
      (when (not g)
        (fail-with 'manipulation-failure action (%out-of-reach over robot arm o at doing)))
      (let ((m (pour-motion w robot arm o target (cadr g))))
        (when (equal? (car m) 'failed)
          (fail-with 'manipulation-failure action
            (string-append "cannot " doing ": the " (value->string arm) " arm's "
                           (value->string (cadr g)) " grasp: " (cadddr m))))))
    (let* ((top (cadr (object-bounds w target)))
           (lo (car (object-bounds w target)))
           (x (/ (+ (car lo) (car top)) 2))
           (y (/ (+ (cadr lo) (cadr top)) 2))
           (name (fresh-name w 'pancake))
           (w2 (assert-object w 'box name (make-pose x y (caddr top)) 'mass 0.05
                 'shapes (list (shape-at (cylinder-shape 0.05 0.01) (make-pose 0 0 0.005))))))
      (set-current-world! w2)
      (%trace! "    poured " o " onto " target ": " name " at " (describe-pose (pose w2 name)))
      name)))

(define (fresh-name w base) (%fresh-name-from w base 1))

(define (%fresh-name-from w base k)
  (let ((n (string->symbol (string-append (symbol->string base) "-" (number->string k)))))
    (if (object? w n) (%fresh-name-from w base (+ k 1)) n)))

(define (flip action)
  (let* ((w (current-world))
         (robot (%robot-of w action))
         (o (param action 'object))
         (tool (param action 'tool)))
    (when (not (object? w o))
      (fail-with 'object-not-found action (%no-object w o "to flip")))
    (when (and tool (not (holding? tool)))
      (fail-with 'manipulation-failure action
        (string-append "flipping needs " (value->string tool) " in a gripper")))
    ;; With a tool, the hand holding it must reach the object; without, any hand.
    (if tool
        (let ((arm (%holding-arm tool)))
          (when (not (grasp-of w robot o arm))
            (fail-with 'manipulation-failure action
              (%out-of-reach w robot arm o (pose w o)
                             (string-append "flip " (value->string o) " with " (value->string tool))))))
        (when (not (reachable? w robot o))
          (fail-with 'object-not-reachable action
            (string-append (value->string o) " is out of reach to flip"))))
    (let* ((p (pose w o))
           ;; Half a turn about its x axis.
           (flipped (pose-compose p '((0 0 0) (1 0 0 0))))
           (turned (assert-pose w o (list (car p) (cadr flipped))))
           ;; It lands where it lay: its lowest point back at the height it had.
           (dz (- (caddr (car (object-bounds w o))) (caddr (car (object-bounds turned o)))))
           (w2 (assert-pose turned o (lift (pose turned o) dz))))
      (set-current-world! w2)
      (%trace! "    flipped " o (if tool (string-append " with " (value->string tool)) ""))
      o)))

(define (turn action)
  (let* ((w (current-world))
         (o (param action 'object))
         (angle (or (param action 'angle) 1.5707963267948966))
         (p (pose w o))
         (w2 (assert-pose w o (pose-compose p (make-pose 0 0 0 angle)))))
    (set-current-world! w2)
    (%trace! "    turned " o)
    o))
