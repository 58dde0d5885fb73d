;; spatula/test: Scheme unit tests.
;;
;;   (test name expr expected)   passes when (equal? expr expected)
;;   (test-error name expr)      passes when evaluating expr raises an error
;;   (test-error name expr "part of the message")
;;
;; Failures print the expression, the expected and the computed value. `spatula test`
;; runs every file in a fresh session and reads the counts with (test-results).

(require-builtin spatula/base)

(provide test test-error test-results %test-check %test-check-error)

(define %passed 0)
(define %failed 0)

;; -> (passed failed)
(define (test-results) (list %passed %failed))

(define (%name->string name)
  (if (string? name) name (display->string name)))

(define (%pass!) (set! %passed (+ %passed 1)) #t)

(define (%fail! name quoted lines)
  (set! %failed (+ %failed 1))
  (displayln (string-append "FAIL " (%name->string name)))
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

(define-syntax test-error
  (syntax-rules ()
    ((_ name expr) (%test-check-error name 'expr (lambda () expr) #f))
    ((_ name expr part) (%test-check-error name 'expr (lambda () expr) part))))
