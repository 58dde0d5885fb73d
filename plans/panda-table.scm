;; A Franka Panda on a table puts a mug, a lego brick and a duck into a tray, each where it
;; stands and where the objects still on the table stay visible from the camera and within
;; the arm's reach.
;;
;;   spatula run plans/panda-table.scm
;;
;; Everything here is PyBullet's own data (../shared/data/pybullet_data): the table, the tray,
;; the objects and the Panda, whose description spatula ships (a fixed base, its hand's +z
;; the approach axis). The Panda has no camera of its own: the scene gives it one on a tripod
;; at the table's far end, looking back at it.

(define data "../shared/data/pybullet_data/")
(define (urdf file) (string-append data file))

(define table-top 0.625)

;; o moved to (x y) with its lowest point just above the table top.
(define (on-table w o x y)
  (let* ((p (pose w o))
         (bottom (caddr (car (object-bounds w o))))
         (z (+ (caddr (car p)) (- table-top bottom) 0.0001)))
    (assert-pose w o (list (list x y z) (cadr p)))))

(define scene
  (let* ((w (assert-urdf (make-world) 'table (urdf "table/table.urdf") (make-pose 0 0 0)))
         (w (assert-urdf w 'panda (urdf "franka_panda/panda.urdf") (make-pose -0.6 0 table-top)))
         (w (park w 'panda))
         (w (assert-urdf w 'tray (urdf "tray/traybox.urdf") (make-pose -0.15 0.3 table-top)))
         (w (assert-urdf w 'mug (urdf "objects/mug.urdf") (make-pose 0 0 1)))
         (w (assert-urdf w 'lego (urdf "lego/lego.urdf") (make-pose 0 0 1)))
         ;; The duck's mesh is y-up: it stands turned a quarter about x, as PyBullet users load it.
         (w (assert-urdf w 'duck (urdf "duck_vhacd.urdf") '((0 0 1) (0.70710678 0 0 0.70710678))))
         (w (on-table w 'mug -0.25 -0.3))
         (w (on-table w 'lego -0.05 -0.22))
         (w (on-table w 'duck -0.35 -0.12)))
    w))

;; The tripod camera: 1.3 m up beyond the table's far end, aimed at the table's middle.
(define tripod
  (camera-pose (camera-looking-at (make-camera (make-pose 0.9 -0.1 1.3)) scene 'table)))

(define world
  (set-robot-description scene 'panda
    `(robot-description
       ,@(filter (lambda (c) (not (equal? (car c) 'camera)))
                 (cdr (robot-description scene 'panda)))
       (camera (pose ,tripod) (fov 1.2) (width 320) (height 240)))))

;; Where perception put the three things, give or take a centimetre and 0.1 rad (in
;; `spatula project plans/panda-table.scm --worlds N`; as written in a plain run).
(set-current-world!
  (vary world '((pose-noise mug 0.01 0.1) (pose-noise lego 0.01 0.1) (pose-noise duck 0.01 0.1))))

(displayln "the Panda's arm: " (arm-info world 'panda 'arm))
(displayln "on the table: " (filter (lambda (o) (stands-on? world o 'table)) '(mug lego duck)))
(displayln "everything stable? " (world-stable? world))

;; Puts o into the tray where it stands and `rest` (still on the table) stays visible and
;; within reach.
(define (into-tray o rest)
  (let ((place (make-designator 'location
                 (append (list (list 'on 'tray) (list 'for o) (list 'in-reach o))
                         (map (lambda (x) (list 'visible x)) rest)
                         (map (lambda (x) (list 'in-reach x)) rest)))))
    (perform (an action ((type picking-up) (object ,o))))
    (perform (an action ((type putting-down) (object ,o) (location ,place))))))

;; The plan, projected on the current world (which it leaves as it was): the final world,
;; the trace and whether every object went in.
(define (tidy-up)
  (top-level
    (with-failure-handling
        ((location-not-found (f) (displayln "no place: " (failure-message f)) (return #f)))
      (into-tray 'mug '(lego duck))
      (into-tray 'lego '(duck))
      (into-tray 'duck '())
      #t)))

(define outcome (tidy-up))

(define final (car outcome))
(displayln "done: " (caddr outcome))
(displayln "in the tray: " (filter (lambda (o) (stands-on? final o 'tray)) '(mug lego duck)))
(displayln "every object stable? " (world-stable? final))
(displayln "the Panda is parked with its hand open: "
           (cdr (assoc 'panda_finger_joint1 (joint-state final 'panda))))
