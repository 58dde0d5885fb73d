;; Visibility from Scheme: cameras, the paper's three renders, occluders, relations and
;; pictures. CPU ray casting, so the numbers are the same on every machine.

(set-render-backend! 'cpu)
(define k (kitchen-world))
(define cam (camera-at-link k 'pr2 'wide_stereo_optical_frame))
(define hidden (assert-pose k 'cup-1 (make-pose 1.35 0.32 0.9)))
(define (close? a b) (< (abs (- a b)) 1e-6))

(test "a camera at the robot's optical frame" (camera? cam) #t)
(test "its pose is the link's" (camera-pose cam) (link-pose k 'pr2 'wide_stereo_optical_frame))
(test "default intrinsics: a Kinect's 58 degrees at 160 x 120"
  (map car (camera-intrinsics cam)) '(hfov width height near far))
(test "the horizontal field of view" (close? (cadr (assoc 'hfov (camera-intrinsics cam))) (* 58 (/ 3.141592653589793 180))) #t)
(test "options override the defaults"
  (cadr (assoc 'width (camera-intrinsics (make-camera (make-pose 0 0 1) 'width 320 'height 240)))) 320)

(test "the cup is visible" (visible? k cam 'cup-1) #t)
(test "the pancake mix is fully visible" (visibility k cam 'mondamin) 1.0)
(test "what the robot sees" (visible-objects k cam) '(mondamin cup-1 bowl-1 spatula-1))
(test "nothing hides the bowl" (occluders k cam 'bowl-1) '())
(test "a cup in front of the pancake mix hides it" (visible? hidden cam 'mondamin) #f)
(test "... and is named as its occluder" (occluders hidden cam 'mondamin) '(cup-1))
(test "the report counts pixels"
  (map car (visibility-report hidden cam 'mondamin))
  '(visible ratio seen-pixels expected-pixels expected-here mask-pixels occluded-fraction occluders))
(test "the paper's plain ratio calls the edge-of-image bottle visible"
  (begin (set-perspective-correction! #f)
         (let ((v (visible? hidden cam 'mondamin))) (set-perspective-correction! #t) v))
  #t)
(test "a lower threshold accepts it"
  (begin (set-visibility-threshold! 0.5)
         (let ((v (visible? hidden cam 'mondamin))) (set-visibility-threshold! 0.9) v))
  #t)
(test "a pose works as a camera (default intrinsics)"
  (visible? k (camera-pose cam) 'cup-1) #t)
(test "an object behind the camera is not visible"
  (visibility k (make-camera (make-pose 0.5 0.6 1.2 3.14159)) 'cup-1) 0.0)

;; Relations.
(test "visibleo: bound" (run* (q) (visibleo k cam 'cup-1)) '(_.0))
(test "visibleo: bound, hidden" (run* (q) (visibleo hidden cam 'mondamin)) '())
(test "visibleo: fresh enumerates the visible objects" (run* (o) (visibleo k cam o))
  '(mondamin cup-1 bowl-1 spatula-1))
(test "occludingo: who hides the pancake mix" (run* (o) (occludingo hidden cam 'mondamin o)) '(cup-1))
(test "occludingo: both bound" (run* (q) (occludingo hidden cam 'mondamin 'cup-1)) '(_.0))
(test "occludingo: both bound, false" (run* (q) (occludingo hidden cam 'mondamin 'bowl-1)) '())
(test "occludingo: what does the cup hide"
  (and (member 'mondamin (run* (o) (occludingo hidden cam o 'cup-1))) #t) #t)
(test-error "visibleo needs a camera" (run 1 (q) (fresh (c) (visibleo k c 'cup-1))) "the camera must be bound")
(test-error "occludingo needs a world" (run 1 (q) (fresh (w) (occludingo w cam 'cup-1 q))) "W must be bound")

;; Pictures and predicted views, written to the system's temporary folder.
(define (tmp name) (string-append (temp-directory) "/" name))
(test "render-png writes a file" (render-png k cam (tmp "spatula-test-scene.png")) (tmp "spatula-test-scene.png"))
(test "render-ids-png returns its legend"
  (map car (render-ids-png k cam (tmp "spatula-test-ids.png")))
  '(floor counter mondamin cup-1 bowl-1 spatula-1))
(test "render-visibility-pngs writes the paper's four images, making the folder"
  (render-visibility-pngs hidden cam 'mondamin (tmp "spatula-test-visibility"))
  (map tmp '("spatula-test-visibility/1-scene.png" "spatula-test-visibility/2-object-centred.png"
             "spatula-test-visibility/3-object-mask.png" "spatula-test-visibility/4-scene-ids.png")))
(define depth (render-depth k cam))
(test "a depth image" (depth-image-size depth) '(160 120))
(test "depth at the image centre is on the counter, in metres"
  (let ((d (depth-image-ref depth 80 60))) (and (> d 0.5) (< d 1.2))) #t)
(test "depth where nothing is" (depth-image-ref (render-depth (make-world) cam) 80 60) #f)
(test "the expected point cloud has a point per pixel that sees something"
  (> (expected-point-cloud k cam (tmp "spatula-test-view.ply")) 10000) #t)

;; Bad input.
(test-error "a zero field of view" (make-camera (make-pose 0 0 1) 'hfov 0) "horizontal field of view 0 rad")
(test-error "a negative field of view" (make-camera (make-pose 0 0 1) 'hfov -1) "horizontal field of view -1 rad")
(test-error "a zero resolution" (make-camera (make-pose 0 0 1) 'width 0) "resolution 0x120")
(test-error "a negative resolution" (make-camera (make-pose 0 0 1) 'height -5) "'height (pixels) must be a non-negative integer")
(test-error "near beyond far" (make-camera (make-pose 0 0 1) 'near 2 'far 1) "far must be finite and greater than near")
(test-error "a NaN camera pose" (visible? k '((+nan.0 0 1) (0 0 0 1)) 'cup-1) "coordinate x is NaN")
(test-error "not a camera" (visible? k 42 'cup-1) "the camera must be a camera")
(test-error "an unknown object" (visible? k cam 'teapot) "no object `teapot`")
(test-error "a missing output folder" (render-png k cam (tmp "spatula-no/such/folder/x.png")) "does not exist; create it first")
(test-error "an unknown backend" (set-render-backend! 'vulkan) "unknown backend 'vulkan; known: 'auto 'cpu 'gpu")
(test-error "a threshold out of range" (set-visibility-threshold! 1.5) "0 to 1")
(test-error "a pixel outside the depth image" (depth-image-ref depth 200 10) "outside the 160x120 image")

;; The perspective correction magnifies an object by 1/cos³ of its centre's angle off the
;; axis, but never beyond the image corner's (1.80 for 58° and 160 × 120): the floor's
;; centre is far outside the picture, and its ratio was 1e-6 of the uncorrected one.
(define kw (kitchen-world))
(define head (robot-camera kw 'pr2))
(set-perspective-correction! #f)
(define floor-plain (visibility kw head 'floor))
(set-perspective-correction! #t)
(define floor-corrected (visibility kw head 'floor))
(test "the floor is corrected at most as much as a corner pixel"
  (and (> floor-plain 0.1) (>= (* floor-corrected 1.81) floor-plain)) #t)
(test "and still less than not at all" (<= floor-corrected floor-plain) #t)
