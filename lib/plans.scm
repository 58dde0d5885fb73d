;; spatula/plans: CRAM's plan language over designators, run in projection.
;;
;; (top-level
;;   (with-retry-counters ((tries 3))
;;     (with-failure-handling
;;         ((location-not-found (f) (do-retry tries (retry))))
;;       (perform (an action ((type putting-down) (object mondamin) (location loc)))))))
;;
;; Failures are conditions (kind, designator, message, plan step) signalled to the
;; innermost handler through escape continuations (Steel's nested `with-handler` re-raise
;; panics the host). A handler clause that neither retries nor returns passes the failure
;; on. `top-level` projects the plan on the current world and restores it afterwards; it
;; returns (final-world trace value), or raises an error showing an unhandled failure, its
;; designator and the plan step.
;;
;; Projection: `perform` changes the belief world the way the real action would, and fails
;; the way it would (not visible, not reachable, no location, nothing held).
;;
;; The trace and pictures are spatula/trace's; what each action does, spatula/actions'.

(require "spatula/failures")
(require "spatula/designators")
(require "spatula/trace")
(require "spatula/actions")
(require-builtin spatula/base)
(require-builtin spatula/projection)
(require-builtin spatula/world)
(require-builtin spatula/designator-core)

(provide top-level seq par try-in-order with-failure-handling retry return
         with-retry-counters do-retry with-next-solutions perform %top-level
         %with-failure-handling %try-in-order %with-next-solutions %fresh-plan-state!)

;; ---------------------------------------------------------------------------
;; Failure handling.

(define %handler-exits (box '()))

(define (%pop-exit!)
  (let ((s (unbox %handler-exits)))
    (when (pair? s) (set-box! %handler-exits (cdr s)))))

;; Inside a failure handler: run the protected body again.
(define (retry)
  (let ((s (unbox %handler-exits)))
    (if (pair? s)
        (let ((k (car s))) (%pop-exit!) (k 'retry))
        (raise-error "retry: only inside a with-failure-handling handler"))))

;; Inside a failure handler: make with-failure-handling return v.
(define (return v)
  (let ((s (unbox %handler-exits)))
    (if (pair? s)
        (let ((k (car s))) (%pop-exit!) (k (cons 'return v)))
        (raise-error "return: only inside a with-failure-handling handler"))))

(define (%run-handler h f)
  (let ((saved (unbox %handler-exits)))
    (dynamic-wind
      (lambda () #f)
      (lambda ()
        (call/cc
          (lambda (k)
            (set-box! %handler-exits (cons k saved))
            (h f)
            (set-box! %handler-exits saved)
            'passed-on)))
      (lambda () (set-box! %handler-exits saved)))))

;; Whether a handler for `named` (a kind, or `failure` for every kind) takes a failure of
;; `kind`; and whether one of a list of such names does.
(define (%names-kind? named kind) (or (equal? named kind) (equal? named 'failure)))
(define (%names-any? names kind)
  (and (pair? names) (or (%names-kind? (car names) kind) (%names-any? (cdr names) kind))))

(define (%find-clause clauses kind)
  (cond ((null? clauses) #f)
        ((%names-kind? (car (car clauses)) kind) (cdr (car clauses)))
        (else (%find-clause (cdr clauses) kind))))

;; Loops in this library are top-level functions with their state as arguments: Steel
;; 0.8.3 never frees a named let's closure nor what it captures (here, the plan's body).
(define (%with-failure-handling clauses body)
  (let ((outcome (%attempt body)))
    (if (car outcome)
        (cdr outcome)
        (let* ((f (cdr outcome))
               (h (%find-clause clauses (failure-kind f))))
          (if (not h)
              (signal f)
              (let ((decision (%run-handler h f)))
                (cond
                  ((equal? decision 'retry) (%with-failure-handling clauses body))
                  ((and (pair? decision) (equal? (car decision) 'return)) (cdr decision))
                  (else (signal f)))))))))

;; (with-failure-handling ((kind (f) handler ...) ...) body ...); kind `failure` matches
;; every failure.
(define-syntax with-failure-handling
  (syntax-rules ()
    ((_ ((kind (var) handler ...) ...) body ...)
     (%with-failure-handling
       (list (cons 'kind (lambda (var) handler ...)) ...)
       (lambda () body ...)))))

(define-syntax with-retry-counters
  (syntax-rules ()
    ((_ ((name n) ...) body ...)
     (let ((name (box n)) ...) body ...))))

;; Runs body (usually (retry)) while the counter has tries left, counting one down.
(define-syntax do-retry
  (syntax-rules ()
    ((_ name body ...)
     (when (> (unbox name) 0)
       (set-box! name (- (unbox name) 1))
       body ...))))

;; The CRAM idiom "on this failure, try the designator's next solution, up to n times" in
;; one form: (with-next-solutions ((var designator n)) (kind ...) body ...) runs body with
;; var bound to the designator; when body fails with one of the kinds (`failure`: any),
;; it runs again with var bound to the next solution, at most n more times. When the tries
;; or the solutions run out, the failure passes on. Each new try is a line of the trace.
(define-syntax with-next-solutions
  (syntax-rules ()
    ((_ ((var designator n)) (kind ...) body ...)
     (%with-next-solutions designator n '(kind ...) (lambda (var) body ...)))))

(define (%with-next-solutions d n kinds body)
  (when (not (designator? d))
    (raise-error (string-append "with-next-solutions: expected a designator whose solutions to try, e.g. (a location ((on counter) (for cup-1))), got "
                                (value->string d))))
  (when (not (and (integer? n) (>= n 0)))
    (raise-error (string-append "with-next-solutions: the number of next solutions to try must be a whole number >= 0, got "
                                (value->string n))))
  (%next-solutions-from d n kinds body))

(define (%next-solutions-from d n kinds body)
  (let ((outcome (%attempt (lambda () (body d)))))
    (if (car outcome)
        (cdr outcome)
        (let* ((f (cdr outcome))
               (next (and (> n 0)
                          (%names-any? kinds (failure-kind f))
                          (next-solution d))))
          (if next
              (begin
                (%trace! "    " (failure-message f) "; trying the next solution")
                (%next-solutions-from next (- n 1) kinds body))
              (signal f))))))

(define-syntax seq
  (syntax-rules () ((_ body ...) (begin body ...))))

;; Projection runs parallel branches one after another, in order.
(define-syntax par
  (syntax-rules () ((_ body ...) (begin body ...))))

(define (%try-in-order thunks) (%try-from thunks #f))

(define (%try-from ts last)
  (if (null? ts)
      (if last (signal last) (fail-with 'plan-failure #f "try-in-order: no branch"))
      (let ((outcome (%attempt (car ts))))
        (if (car outcome) (cdr outcome) (%try-from (cdr ts) (cdr outcome))))))

(define-syntax try-in-order
  (syntax-rules () ((_ body ...) (%try-in-order (list (lambda () body) ...)))))

;; ---------------------------------------------------------------------------
;; Projecting a plan.

(define (%top-level thunk)
  ;; The belief state is the same afterwards however the plan ends (projection changes
  ;; only its copy): also when a Scheme error passes through.
  (let ((start (current-world))
        (final (box #f)))
    (%reset-trace!)
    (let ((outcome
           (dynamic-wind
             (lambda () #f)
             (lambda () (let ((o (%attempt thunk))) (set-box! final (current-world)) o))
             (lambda ()
               (set-current-world! start)
               (%set-current-step! #f)))))
      (if (car outcome)
          (list (unbox final) (plan-trace) (cdr outcome))
          (let ((f (cdr outcome)))
            ;; Kept for `spatula project`, which reports the failure a world's plan ended with.
            (%note-unhandled! (failure-kind f) (failure-message f) (failure-designator f) (failure-step f))
            (raise-error (string-append "unhandled failure: " (failure->string f))))))))

(define-syntax top-level
  (syntax-rules () ((_ body ...) (%top-level (lambda () body ...)))))

(define (perform action)
  (when (not (and (designator? action) (equal? (designator-kind action) 'action)))
    (raise-error (string-append "perform: expected an action designator, e.g. (an action ((type picking-up) (object cup-1))), got "
                                (value->string action))))
  ;; A malformed action is the program's mistake, not the world's refusal: an error, before
  ;; the step is counted or traced, that no failure handler retries.
  (%check-action action)
  (check-time)
  (let ((n (%next-step!)))
    (%set-current-step!
      (string-append "step " (number->string n) ": " (designator-description action)))
    (%trace! "step " n ": " (designator-get action 'type))
    (let ((v (%perform-action action)))
      (when (%render-dir-now)
        (%picture! (current-world) (%robot-of (current-world) action)))
      v)))

;; New boxes for a session cloned from a template (see %fresh-designator-state!).
(define (%fresh-plan-state!)
  (set! %handler-exits (box '()))
  (%fresh-trace-state!))
