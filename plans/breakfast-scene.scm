;; A scene for `spatula render plans/breakfast-scene.scm --out DIR`: where can the cup go on
;; the counter so that the robot still sees the mondamin and reaches the cup, and where on
;; the table can the bowl go? The pictures: the scene from the robot's camera and from
;; above with the cup and the bowl at their first solutions, the ID image, and the two
;; designators' costmaps (the paper's Figs. 3, 6 and 7).

(define w (kitchen-world))

(define cup-spot
  (a location ((on counter) (for cup-1) (visible mondamin) (in-reach cup-1))))
(define bowl-spot (a location ((on table) (for bowl-1))))

(define w-cup (assert-pose w 'cup-1 (reference cup-spot)))
(define w-both (assert-pose w-cup 'bowl-1 (reference bowl-spot)))

;; The file's last value is the world the pictures show.
w-both
