;; spatula/explain: why a predicate or a designator answered what it did, and `help`.
;;
;;   (explain (stable? w 'cup-1))            which object moved, how far, in what time
;;   (explain (visible? w cam 'mondamin))    seen/expected pixels, the ratio, the occluders
;;   (explain (reachable? w 'pr2 'cup-1))    IK's errors per arm and grasp
;;   (explain d)  (explain (reference d))    a designator's search: tries, rejections
;;                                            per check with example candidates
;;
;; The explanation is printed; the form's value is returned, so (explain expr) can stand
;; wherever expr did. A search that fails is explained and its failure returned (not raised).

(require "spatula/failures")
(require "spatula/designators")
(require-builtin spatula/base)
(require-builtin spatula/designator-core)
(require-builtin spatula/physics)
(require-builtin spatula/render)
(require-builtin spatula/robot)
(require-builtin spatula/help)

(provide explain %explain help)

;; Steel's prelude has a `help` macro of its own (for its doc strings); this one shows
;; spatula's reference text: (help), (help 'stable?), (help "visib").
(define-syntax help
  (syntax-rules ()
    ((_) (%help))
    ((_ x) (%help x))))

(define-syntax explain
  (syntax-rules ()
    ;; A designator written inline, (a location ((on counter) ...)), is a value, not a
    ;; call: its kind and description are data, never evaluated as arguments. (Matched by
    ;; shape: Steel does not match a macro's literals against names another module gave.)
    ((_ (d kind ((key value ...) ...)))
     (%explain #f (lambda () '()) (lambda () (d kind ((key value ...) ...)))))
    ((_ (f arg ...)) (%explain 'f (lambda () (list arg ...)) (lambda () (f arg ...))))
    ((_ x) (%explain #f (lambda () (list x)) (lambda () x)))))

;; Prints an explanation, ending its last line.
(define (%say text)
  (display text)
  (when (not (and (> (string-length text) 0)
                  (equal? (string-ref text (- (string-length text) 1)) #\newline)))
    (newline)))

;; The value of (thunk), or the failure it signalled (explain shows why, then hands the
;; failure back instead of raising it).
(define (%value-or-failure thunk)
  (let ((outcome (%attempt thunk)))
    (cdr outcome)))

(define (%explain-predicate name args)
  (cond ((equal? name 'stable?) (apply stable? args))
        ((equal? name 'visible?) (apply visible? args))
        ((equal? name 'reachable?) (apply reachable? args))
        (else #f)))

(define (%explain name args value)
  (cond
    ((member name '(stable? visible? reachable?))
     (let ((as (args)))
       (%say (%explanation name as))
       (%explain-predicate name as)))
    ((member name '(reference next-solution))
     ;; Explain the designator after the search, also when it gave up (dynamic-wind's
     ;; after thunk runs on the error's way out; a handler that re-raised would panic
     ;; Steel inside another with-handler).
     (let ((as (args)))
       (if (and (pair? as) (designator? (car as)))
           (let ((result (box #f)))
             (dynamic-wind
              (lambda () #f)
              ;; The arguments already evaluated: (value) would make a second designator
              ;; from an inline (a location ...) and resolve that one instead.
              (lambda ()
                (let ((v (%value-or-failure
                           (lambda ()
                             (if (equal? name 'reference)
                                 (apply reference as)
                                 (apply next-solution as))))))
                  (set-box! result v)
                  v))
              (lambda ()
                (let ((v (unbox result)))
                  (%say (%explain-designator (if (designator? v) v (car as))))))))
           (value))))
    (else
     (let ((v (value)))
       (if (designator? v)
           (%say (%explain-designator v))
           (displayln (string-append
                       "explain: nothing to explain about "
                       (value->string v)
                       "; it explains stable?, visible?, reachable? and designators")))
       v))))
