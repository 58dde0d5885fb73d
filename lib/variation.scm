;; How the belief state of a plan varies from world to world, for `spatula project` (and
;; `spatula run --world-seed K`, which replays world K):
;;
;;   (define w0 (vary w '((pose-noise 0.02 0.1)          ; every free object: σ 2 cm, 0.1 rad
;;                        (pose-noise cup-1 0.05 0)      ; one object
;;                        (present mondamin 0.8)         ; there with probability 0.8
;;                        (start-region pr2 (0.3 0.4) (0.8 0.9)))))
;;
;; Without a world seed (a plain `spatula run`, the REPL) `vary` gives the world as written,
;; after checking the variations against it. `(custom ,f)` calls (f world seed) for what
;; the others do not say; f returns the varied world.

(require-builtin spatula/base)
(require-builtin spatula/world)
(require-builtin spatula/projection)

(provide vary)

(define (vary w specs)
  (when (not (world? w))
    (raise-error (string-append "vary: the world must be a world such as (kitchen-world), got "
                                (value->string w))))
  (when (not (list? specs))
    (raise-error (string-append "vary: the variations must be a list such as '((pose-noise 0.02 0.1)), got "
                                (value->string specs))))
  (for-each (lambda (s) (%check-spec w s)) specs)
  (if (world-seed)
      (%check-varied w (%vary-from w specs 0))
      w))

(define (%custom? spec) (and (pair? spec) (equal? (car spec) 'custom)))

(define (%check-spec w spec)
  (if (%custom? spec)
      (when (not (and (= (length spec) 2) (procedure? (cadr spec))))
        (raise-error (string-append "vary: (custom procedure) takes one procedure of a world and a seed, got "
                                    (value->string spec))))
      (%check-variation w spec)))

(define (%vary-from w specs i)
  (if (null? specs)
      w
      (%vary-from (%vary-one w (car specs) i) (cdr specs) (+ i 1))))

(define (%vary-one w spec i)
  (if (%custom? spec)
      (let ((out ((cadr spec) w (%custom-seed i))))
        (when (not (world? out))
          (raise-error (string-append "vary: the custom variation must return a world, got "
                                      (value->string out))))
        out)
      (%vary-step w spec i)))
