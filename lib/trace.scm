;; spatula/trace: what a plan's projection says as it goes: the trace lines of the running
;; (or last) top-level plan, its step count, and with `spatula run --render DIR` a picture
;; of the robot's view after each step and of each drive from above. Its boxes are made new
;; for each session a template makes (%fresh-trace-state!); other libraries reach them
;; only through these functions (a module importing a box keeps the old one).

(require-builtin spatula/base)
(require-builtin spatula/robot)
(require-builtin spatula/render)

(provide set-trace-output! %trace! plan-trace set-render-dir! %picture! %path-picture!
         %render-dir-now %next-step! %reset-trace! %fresh-trace-state!)

(define %trace (box '()))
(define %step (box 0))
(define %trace-output (box #t))

(define (set-trace-output! on)
  (when (not (boolean? on))
    (raise-error (string-append "set-trace-output!: expected #t (print each traced line) or #f, got "
                                (value->string on))))
  (set-box! %trace-output on))

(define (%trace! . parts)
  (let ((line (apply string-append (map (lambda (p) (if (string? p) p (value->string p))) parts))))
    (set-box! %trace (cons line (unbox %trace)))
    (when (unbox %trace-output) (displayln line))))

;; The lines traced by the running (or last) top-level plan.
(define (plan-trace) (reverse (unbox %trace)))

;; A new plan: no lines, no steps.
(define (%reset-trace!)
  (set-box! %trace '())
  (set-box! %step 0))

;; The next step's number (counting it).
(define (%next-step!)
  (set-box! %step (+ (unbox %step) 1))
  (unbox %step))

;; With `spatula run --render DIR`: the robot's view after each step, DIR/step-NN.png, and
;; the path of each drive from above, DIR/step-NN-path.png.
(define %render-dir (box #f))

;; New boxes for a session cloned from a template (see %fresh-designator-state!).
(define (%fresh-trace-state!)
  (set! %trace (box '()))
  (set! %step (box 0))
  (set! %trace-output (box #t))
  (set! %render-dir (box #f)))

(define (set-render-dir! dir)
  (when (not (or (not dir) (string? dir)))
    (raise-error (string-append "set-render-dir!: expected a folder name (a string) or #f (no pictures), got "
                                (value->string dir))))
  (when (and dir (%sandboxed?))
    (raise-error "set-render-dir!: a sandboxed session writes no files (pictures included); #f is accepted"))
  (set-box! %render-dir dir))

;; The folder pictures go to, or #f.
(define (%render-dir-now) (unbox %render-dir))

;; The view of `robot`'s camera in w after the step, when pictures are asked for.
(define (%picture! w robot)
  (let ((dir (unbox %render-dir)))
    (when dir
      (let* ((n (unbox %step))
             (file (string-append dir "/step-" (if (< n 10) "0" "") (number->string n) ".png")))
        (render-png w (robot-camera w robot 'width 320 'height 240) file)
        (%trace! "    picture: " file)))))

(define (%path-picture! w path)
  (let ((dir (unbox %render-dir)))
    (when dir
      (let* ((n (unbox %step))
             (file (string-append dir "/step-" (if (< n 10) "0" "") (number->string n) "-path.png")))
        (path-png w path file)
        (%trace! "    path picture: " file)))))
