;; spatula/failures: CRAM's failures. A failure has a kind (location-not-found,
;; object-not-found, ...), the designator that failed (or #f), a message and the plan step
;; it happened in. `fail-with` signals one to the innermost handler (`%attempt`, which the
;; plan language's with-failure-handling and try-in-order are built on); without a handler
;; it is an error. Handlers are escape continuations: Steel's nested `with-handler` re-raise
;; panics the host.

(require-builtin spatula/base)
(require-builtin spatula/designator-core)

(provide make-failure failure? failure-kind failure-designator failure-message failure-step
         failure->string fail-with signal %set-current-step! %need-failure %attempt
         %fresh-failure-state!)

;; The plan step being performed (set by the plan language), kept with each failure.
;; Other modules set it through %set-current-step!: an imported box would stay the one of
;; the template a session was cloned from (see %fresh-failure-state!).
(define %current-step (box #f))
(define (%set-current-step! s) (set-box! %current-step s))

(struct %failure (kind designator message step))

(define (failure? v) (%failure? v))

(define (%need-failure fname v)
  (when (not (%failure? v))
    (raise-error (string-append fname ": expected a failure (from make-failure, or given to a "
                                "with-failure-handling clause), got " (value->string v)))))

(define (failure-kind f) (%need-failure "failure-kind" f) (%failure-kind f))
(define (failure-designator f) (%need-failure "failure-designator" f) (%failure-designator f))
(define (failure-message f) (%need-failure "failure-message" f) (%failure-message f))
(define (failure-step f) (%need-failure "failure-step" f) (%failure-step f))

;; Kind (a symbol such as location-not-found), designator (or #f), message (a string).
(define (make-failure kind designator message)
  (when (not (symbol? kind))
    (raise-error (string-append "make-failure: the kind must be a symbol such as 'location-not-found, got "
                                (value->string kind))))
  (when (not (or (not designator) (designator? designator)))
    (raise-error (string-append "make-failure: the designator must be a designator or #f, got "
                                (value->string designator))))
  (when (not (string? message))
    (raise-error (string-append "make-failure: the message must be a string, got "
                                (value->string message))))
  (%failure kind designator message (unbox %current-step)))

(define (failure->string f)
  (%need-failure "failure->string" f)
  (string-append (symbol->string (failure-kind f)) ": " (failure-message f)
                 (if (failure-designator f)
                     (string-append "\n  designator: " (designator-description (failure-designator f)))
                     "")
                 (if (failure-step f)
                     (string-append "\n  plan step: " (failure-step f))
                     "")))

(define %failure-handlers (box '()))

;; New boxes for a session cloned from a template (see %fresh-designator-state!).
(define (%fresh-failure-state!)
  (set! %current-step (box #f))
  (set! %failure-handlers (box '())))
(define (%push-failure-handler! h) (set-box! %failure-handlers (cons h (unbox %failure-handlers))))

;; Thunk -> (#t . value) | (#f . failure): the thunk's value, or the failure it signalled.
;; The handler stack is restored to what it was on every way out: a failure (the handler
;; escapes), a return, and a Scheme error passing through (dynamic-wind's after thunk),
;; else a stale handler would later jump into a dead continuation.
(define (%attempt thunk)
  (let ((saved (unbox %failure-handlers)))
    (dynamic-wind
      (lambda () #f)
      (lambda ()
        (call/cc
          (lambda (k)
            (%push-failure-handler! (lambda (f) (set-box! %failure-handlers saved) (k (cons #f f))))
            (let ((v (thunk)))
              (set-box! %failure-handlers saved)
              (cons #t v)))))
      (lambda () (set-box! %failure-handlers saved)))))

;; Signals a failure to the innermost handler; never returns. (CRAM's `fail` with a kind;
;; miniKanren's `fail` is the goal that never succeeds.)
(define (fail-with kind designator message)
  (signal (make-failure kind designator message)))

;; Passes a failure on to the innermost handler (or raises it as an error).
(define (signal f)
  (%need-failure "signal" f)
  (let ((hs (unbox %failure-handlers)))
    (if (pair? hs)
        ((car hs) f)
        (raise-error (failure->string f)))))
