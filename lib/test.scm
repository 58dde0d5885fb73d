;; spatula/test: Scheme unit tests.
;;
;;   (test name expr expected)   passes when (equal? expr expected)
;;   (test-approx name expr expected [tolerance])
;;                               passes when numbers, or lists of them (poses), differ by
;;                               at most tolerance (default 1e-6) each
;;   (test-error name expr)      passes when evaluating expr raises an error
;;   (test-error name expr "part of the message")
;;
;; Failures print the test's line, the expression, the expected and the computed value.
;; `spatula test` runs every file in a fresh session, one top-level form at a time, and reads
;; the counts with (test-results).

(require-builtin spatula/base)

(provide test test-approx test-error test-results %test-check %test-check-approx
         %test-check-error %test-at!)

(define %passed 0)
(define %failed 0)
(define %line #f)

;; The runner says which line the next form starts on.
(define (%test-at! line) (set! %line line))

;; -> (passed failed)
(define (test-results) (list %passed %failed))

(define (%name->string name)
  (if (string? name) name (display->string name)))

(define (%pass!) (set! %passed (+ %passed 1)) #t)

(define (%fail! name quoted lines)
  (set! %failed (+ %failed 1))
  (displayln (string-append "FAIL " (%name->string name)
                            (if %line (string-append " (line " (number->string %line) ")") "")))
  (displayln (string-append "  expression: " (value->string quoted)))
  (for-each (lambda (l) (displayln (string-append "  " l))) lines)
  #f)

;; Runs thunk; returns (ok . value) or (error . message).
(define (%try thunk)
  (with-handler
    (lambda (e)
      (cons 'error (if (error-object? e) (error-object-message e) (value->string e))))
    (cons 'ok (thunk))))

(define (%test-check name quoted thunk expected-thunk)
  (let ((computed (%try thunk))
        (expected (%try expected-thunk)))
    (cond
      ((eq? (car expected) 'error)
       (%fail! name quoted (list (string-append "the expected value raised: " (cdr expected)))))
      ((eq? (car computed) 'error)
       (%fail! name quoted
         (list (string-append "expected: " (value->string (cdr expected)))
               (string-append "computed: error: " (cdr computed)))))
      ((equal? (cdr computed) (cdr expected)) (%pass!))
      (else
        (%fail! name quoted
          (list (string-append "expected: " (value->string (cdr expected)))
                (string-append "computed: " (value->string (cdr computed)))))))))

(define (%close? a b tolerance)
  (cond ((and (number? a) (number? b)) (<= (abs (- a b)) tolerance))
        ((and (pair? a) (pair? b)) (and (%close? (car a) (car b) tolerance) (%close? (cdr a) (cdr b) tolerance)))
        (else (equal? a b))))

(define (%test-check-approx name quoted thunk expected-thunk tolerance)
  (let ((computed (%try thunk))
        (expected (%try expected-thunk)))
    (cond
      ((not (and (number? tolerance) (>= tolerance 0)))
       (%fail! name quoted (list (string-append "the tolerance must be a number >= 0, got " (value->string tolerance)))))
      ((eq? (car expected) 'error)
       (%fail! name quoted (list (string-append "the expected value raised: " (cdr expected)))))
      ((eq? (car computed) 'error)
       (%fail! name quoted
         (list (string-append "expected: " (value->string (cdr expected)))
               (string-append "computed: error: " (cdr computed)))))
      ((%close? (cdr computed) (cdr expected) tolerance) (%pass!))
      (else
        (%fail! name quoted
          (list (string-append "expected: " (value->string (cdr expected)) " (each number within "
                               (number->string tolerance) ")")
                (string-append "computed: " (value->string (cdr computed)))))))))

(define (%contains? text part) (%contains-from? text part 0))

;; A top-level loop: Steel 0.8.3 never frees a named let's closure nor what it captures.
(define (%contains-from? text part i)
  (let ((n (string-length text)) (m (string-length part)))
    (cond
      ((> (+ i m) n) #f)
      ((string=? (substring text i (+ i m)) part) #t)
      (else (%contains-from? text part (+ i 1))))))

(define (%test-check-error name quoted thunk part)
  (let ((computed (%try thunk)))
    (cond
      ((eq? (car computed) 'ok)
       (%fail! name quoted
         (list "expected: an error"
               (string-append "computed: " (value->string (cdr computed))))))
      ((or (not part) (%contains? (cdr computed) part)) (%pass!))
      (else
        (%fail! name quoted
          (list (string-append "expected: an error mentioning " (value->string part))
                (string-append "computed: error: " (cdr computed))))))))

(define-syntax test
  (syntax-rules ()
    ((_ name expr expected)
     (%test-check name 'expr (lambda () expr) (lambda () expected)))))

(define-syntax test-approx
  (syntax-rules ()
    ((_ name expr expected)
     (%test-check-approx name 'expr (lambda () expr) (lambda () expected) 1e-6))
    ((_ name expr expected tolerance)
     (%test-check-approx name 'expr (lambda () expr) (lambda () expected) tolerance))))

(define-syntax test-error
  (syntax-rules ()
    ((_ name expr) (%test-check-error name 'expr (lambda () expr) #f))
    ((_ name expr part) (%test-check-error name 'expr (lambda () expr) part))))
