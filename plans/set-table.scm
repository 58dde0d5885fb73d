;; Setting the table, projected on the default kitchen: two mugs go on a tray, placed so
;; that neither hides the other from the robot (the paper's example: the robot must be
;; able to see both when it comes back for them), the tray is carried to the table with
;; its load, the plate is set beside it and the cup beside the plate.
;;
;; Run: spatula run plans/set-table.scm

;; The belief state: the kitchen's counter cleared of the bowl and the spatula, a tray and
;; two mugs on it; each thing where perception put it give or take 2 cm and 0.1 rad (in
;; `spatula project plans/set-table.scm --worlds N`; as written in a plain run).
(set-current-world!
  (let* ((w (retract-object (retract-object (current-world) 'bowl-1) 'spatula-1))
         (w (assert-object w 'tray 'tray-1 (make-pose 1.40 0.95 0.90)))
         (w (assert-object w 'mug 'mug-1 (make-pose 1.25 0.45 0.90)))
         (w (assert-object w 'mug 'mug-2 (make-pose 1.30 0.70 0.90))))
    (vary w '((pose-noise 0.02 0.1)))))

;; As a CRAM plan does: the arms parked before the robot drives.
;; Where the hand holding `held` reaches obj, to put it down there.
(define (go-to-reach-with held obj)
  (perform (an action ((type park-arms))))
  (perform (an action ((type navigating)
                       (location (a location ((to reach) (object ,obj)
                                              (arm ,(holding-arm (current-world) held)))))))))

;; Goes where obj can be reached and picks it up. When the arm cannot get to it from there
;; (its way in or out would hit something), the next place to stand, as a CRAM plan
;; retries: twice.
(define (fetch obj)
  (with-next-solutions ((stand (a location ((to reach) (object ,obj))) 2)) (manipulation-failure)
    (perform (an action ((type park-arms))))
    (perform (an action ((type navigating) (location ,stand))))
    (perform (an action ((type looking-at) (target ,obj))))
    (perform (an action ((type picking-up) (object ,obj))))))

;; Puts obj down at the first of loc's solutions the hand holding it can lower it onto
;; (`in-reach` asks that arm to reach the place, not that the way down be free), trying
;; three.
(define (place-at obj loc)
  (with-next-solutions ((here loc 3)) (manipulation-failure)
    (perform (an action ((type putting-down) (object ,obj) (location ,here))))))

;; Picks obj up, goes where `support` can be reached and puts obj down at loc there.
(define (move obj support loc)
  (fetch obj)
  (go-to-reach-with obj support)
  (place-at obj loc))

(define result
  (top-level
    ;; Both mugs on the tray; the second may not hide the first.
    (move 'mug-1 'tray-1 (a location ((on tray-1) (for mug-1) (in-reach mug-1))))
    (move 'mug-2 'tray-1 (a location ((on tray-1) (for mug-2) (in-reach mug-2) (not-occluding mug-1))))
    ;; The tray, mugs and all, to the table.
    (fetch 'tray-1)
    ;; The table is small: the plate comes off it while the tray goes down, then is set
    ;; again beside the tray.
    (fetch 'plate-1)
    (place-at 'tray-1 (a location ((on table) (for tray-1) (in-reach tray-1))))
    (place-at 'plate-1 (a location ((on table) (for plate-1) (in-reach plate-1) (not-occluding mug-1))))
    ;; The cup beside the plate.
    (move 'cup-1 'plate-1 (a location ((on table) (for cup-1) (in-reach cup-1) (near plate-1))))
    'done))

(define final (car result))
(displayln "")
(displayln "on the table: " (contacts final 'table))
(displayln "on the tray: " (contacts final 'tray-1))
(displayln "every object stable? " (world-stable? final))
