;; What spatula knows about kinds of things: a class hierarchy over the catalog's types and
;; the links of kitchens read from URDFs, and what each class says about using it.
;;
;; Each entry is (class (is-a parent ...) (key value ...) ...). A catalog type is a class
;; of its own name. A class inherits what its parents say unless it says otherwise. The keys
;; spatula reads:
;;   (grasps g ...)      the grasps that suit it, best first
;;   (opens joint)       it opens by moving its own joint (a drawer, a door)
;;   (opens door)        it opens by moving a door, a link on a joint under it (a fridge)
;;   (holds class ...)   what may be put in it or on it
;; `link-names` gives a link its class by its name: `*` matches any run of characters, and
;; the first pattern that matches wins. (define-object-class world ...) and
;; (define-link-class world pattern class) add to both.
(object-classes
  (thing)
  (movable (is-a thing))
  (fixture (is-a thing))
  (container (is-a thing) (holds movable))
  (supporting-surface (is-a thing) (holds movable))
  ;; Things a robot carries.
  (drinking-vessel (is-a container movable) (grasps side top) (holds liquid cutlery))
  (cup (is-a drinking-vessel))
  (mug (is-a drinking-vessel) (grasps side top))
  (dish (is-a movable) (grasps side top))
  (bowl (is-a container dish) (holds food liquid cutlery))
  (plate (is-a dish supporting-surface) (holds food cutlery))
  (tray (is-a supporting-surface movable) (grasps side))
  (bottle (is-a container movable) (grasps side top) (holds liquid))
  (milk (is-a bottle))
  (box (is-a container movable) (grasps side top) (holds movable))
  (cereal (is-a box))
  (cookware (is-a container movable) (grasps side))
  (pot (is-a cookware))
  (pan (is-a cookware supporting-surface) (holds food))
  (cutlery (is-a movable) (grasps top side))
  (spoon (is-a cutlery))
  (spatula (is-a cutlery))
  (appliance (is-a fixture))
  (pancake-maker (is-a appliance supporting-surface) (holds food))
  ;; Furniture and the parts of a kitchen.
  (furniture (is-a fixture))
  (counter (is-a furniture supporting-surface))
  (counter-top (is-a supporting-surface fixture))
  (table (is-a furniture supporting-surface))
  (stove (is-a appliance supporting-surface))
  (floor (is-a fixture supporting-surface))
  (drawer (is-a container fixture) (opens joint))
  (door (is-a fixture) (opens joint))
  (handle (is-a fixture))
  (fridge (is-a container appliance) (opens door))
  (oven (is-a container appliance) (opens door))
  (dishwasher (is-a container appliance) (opens door))
  (link-names
    ("*handle*" handle)
    ("*knob*" handle)
    ("*_drawer_main" drawer)
    ("*_drawer" drawer)
    ("*fridge_main" fridge)
    ("*oven_main" oven)
    ("*dish_washer_main" dishwasher)
    ("*_door" door)
    ("*_surface" counter-top)
    ("*_top" counter-top)))
