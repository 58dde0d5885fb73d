;; spatula/mk: miniKanren for Steel Scheme.
;;
;; The standard interface (run, run*, fresh, conde, ==, =/=, symbolo, numbero, stringo,
;; absento, conda, condu, onceo, project, succeed, fail, defrel) with faster-miniKanren's
;; search (the same interleaving, so the same answers in the same order) and its reified
;; answer format: _.0, (=/= ((_.0 foo))), (sym _.0), (absento (foo _.0)).
;;
;; Written for Steel 0.8.3. Two host facts shape the code:
;; - A lambda in tail position whose body tail-calls the enclosing top-level function is
;;   miscompiled (a jump to the lambda's own start). Every suspension therefore binds the
;;   call's result before returning it: `suspend` (exported for relations written over
;;   host predicates, which suspend their streams the same way).
;; - Steel has no multiple values: unification returns (S . added) or #f.

(require-builtin spatula/logic)
(require-builtin spatula/base)

(provide run run* fresh conde == =/= symbolo numbero stringo absento
         conda condu onceo project succeed fail defrel
         ;; for relations written in Scheme over host predicates (lib/relations.scm)
         walk* %mk-state-S %mk-disj-list suspend
         ;; macros expand to these
         %mk-take %mk-bind %mk-mplus %mk-reify %mk-reify-goal %mk-empty-state %mk-ifa-loop
         %mk-ifu-loop)

;; ---------------------------------------------------------------------------
;; Variables, substitutions, walk and unify are native (spatula/logic, in Rust): a
;; variable is an identity, a substitution a persistent map from variable ids to terms.

(define var? %mk-var?)
(define var-eq? %mk-var-eq?)

;; The sentinel for "no value" in lookups.
(define %mk-unbound (list '%mk-unbound))
(define (unbound? v) (eq? v %mk-unbound))

(define empty-S (%mk-map))

;; Term, Subst -> Term
(define walk %mk-walk)

;; Var, Term, Subst -> Boolean
(define occurs-check %mk-occurs?)

;; Term, Term, Subst -> (Subst . Added) | #f
;; Added lists the associations made, in the order faster-miniKanren makes them.
(define unify %mk-unify)

;; (Listof Association), Subst -> (Subst . Added) | #f
(define (unify* S+ S)
  (unify (map car S+) (map cdr S+) S))

;; ---------------------------------------------------------------------------
;; Constraint records and the store. A record is (T D A): T the type tag ('num 'str 'sym)
;; or #f, D a list of disequalities (each a list of associations), A a list of absento
;; terms. The store maps a representative var's id to its record.

(define empty-c (list #f '() '()))
(define (c-T c) (car c))
(define (c-D c) (cadr c))
(define (c-A c) (caddr c))
(define (c-with-T c T) (list T (c-D c) (c-A c)))
(define (c-with-D c D) (list (c-T c) D (c-A c)))
(define (c-with-A c A) (list (c-T c) (c-D c) A))
(define (c-empty? c) (and (not (c-T c)) (null? (c-D c)) (null? (c-A c))))

(struct %mk-state (S C))

(define %mk-empty-state (%mk-state empty-S (%mk-map)))

(define (state-with-C st C) (%mk-state (%mk-state-S st) C))

;; State, Var -> Record
(define (lookup-c st x)
  (%mk-map-ref (%mk-state-C st) x empty-c))

(define (set-c st x c)
  (state-with-C st (%mk-map-set (%mk-state-C st) x c)))

(define (remove-c x st) (set-c st x empty-c))

;; ---------------------------------------------------------------------------
;; Search streams: #f | thunk | State | (State . thunk).
;; A State is a struct, never a pair, so a single result is never read as two.

(define-syntax suspend
  (syntax-rules ()
    ((_ body) (lambda () (let ((%mk-r body)) %mk-r)))))

;; SearchStream, Thunk -> SearchStream
(define (%mk-mplus stream f)
  (cond
    ((not stream) (f))
    ((procedure? stream) (suspend (%mk-mplus (f) stream)))
    ((and (pair? stream) (procedure? (cdr stream)))
     (cons (car stream)
           (let ((f^ (cdr stream)))
             (suspend (%mk-mplus (f) f^)))))
    (else (cons stream f))))

;; SearchStream, Goal -> SearchStream
(define (%mk-bind stream g)
  (cond
    ((not stream) #f)
    ((procedure? stream) (suspend (%mk-bind (stream) g)))
    ((and (pair? stream) (procedure? (cdr stream)))
     (let ((f (cdr stream)))
       (%mk-mplus (g (car stream))
                  (suspend (%mk-bind (f) g)))))
    (else (g stream))))

;; Int | #f, Thunk -> (Listof Answer)
(define (%mk-take n f)
  (if (and n (= n 0))
      '()
      (let ((stream (f)))
        (cond
          ((not stream) '())
          ((procedure? stream) (%mk-take n stream))
          ((and (pair? stream) (procedure? (cdr stream)))
           (cons (car stream) (%mk-take (and n (- n 1)) (cdr stream))))
          (else (list stream))))))

(define-syntax bind*
  (syntax-rules ()
    ((_ e) e)
    ((_ e g0 g ...) (bind* (%mk-bind e g0) g ...))))

(define-syntax mplus*
  (syntax-rules ()
    ((_ e) e)
    ((_ e0 e ...) (%mk-mplus e0 (suspend (mplus* e ...))))))

;; (fresh (x ...) g0 g ...) -> Goal
(define-syntax fresh
  (syntax-rules ()
    ((_ (x ...) g0 g ...)
     (lambda (%mk-st)
       (suspend
         (let ((x (%mk-var)) ...)
           (bind* (g0 %mk-st) g ...)))))))

;; (conde (g0 g ...) ...) -> Goal
(define-syntax conde
  (syntax-rules ()
    ((_ (g0 g ...) (g1 g^ ...) ...)
     (lambda (%mk-st)
       (suspend
         (mplus*
           (bind* (g0 %mk-st) g ...)
           (bind* (g1 %mk-st) g^ ...) ...))))))

(define-syntax run
  (syntax-rules ()
    ((_ n (q) g0 g ...)
     (%mk-take n
       (suspend
         ((fresh (q) g0 g ... (%mk-reify-goal q)) %mk-empty-state))))
    ;; Not written as a recursive use of `run`: Steel 0.8.3's hygiene confuses a binder the
    ;; expansion introduces with a user variable of the same name, e.g. (run* (x y) ...).
    ((_ n (q0 q1 q ...) g0 g ...)
     (%mk-take n
       (suspend
         ((fresh (%mk-q)
            (fresh (q0 q1 q ...) g0 g ... (== (list q0 q1 q ...) %mk-q))
            (%mk-reify-goal %mk-q))
          %mk-empty-state))))
    ;; The Reasoned Schemer's spelling: (run 3 q goal ...) for (run 3 (q) goal ...).
    ((_ n q g0 g ...) (run n (q) g0 g ...))))

;; The last goal of a run: reify the query variable and end the answer's stream.
(define (%mk-reify-goal q)
  (lambda (%mk-st)
    (cons ((%mk-reify q) %mk-st) (lambda () (lambda () #f)))))

(define-syntax run*
  (syntax-rules ()
    ((_ (q0 q ...) g0 g ...) (run #f (q0 q ...) g0 g ...))
    ((_ q g0 g ...) (run #f (q) g0 g ...))))

(define-syntax defrel
  (syntax-rules ()
    ((_ (name arg ...) g) (define (name arg ...) g))
    ((_ (name arg ...) g ...) (define (name arg ...) (fresh () g ...)))))

;; ---------------------------------------------------------------------------
;; Committed choice: conda, condu, onceo.

;; SearchStream, Goal, Thunk (the remaining lines) -> SearchStream
(define (%mk-ifa-loop stream g rest)
  (cond
    ((not stream) (rest))
    ((procedure? stream)
     (suspend (%mk-ifa-loop (stream) g rest)))
    (else (g stream))))

;; As %mk-ifa-loop, keeping only the first answer of the head.
(define (%mk-ifu-loop stream g rest)
  (cond
    ((not stream) (rest))
    ((procedure? stream)
     (suspend (%mk-ifu-loop (stream) g rest)))
    ((and (pair? stream) (procedure? (cdr stream))) (g (car stream)))
    (else (g stream))))

(define-syntax %mk-ifa
  (syntax-rules ()
    ((_ loop st) #f)
    ((_ loop st (g0 g ...) line ...)
     (loop (g0 st)
           (lambda (%mk-s) (bind* %mk-s g ...))
           (lambda () (%mk-ifa loop st line ...))))))

(define-syntax conda
  (syntax-rules ()
    ((_ line0 line ...)
     (lambda (%mk-st)
       (suspend (%mk-ifa %mk-ifa-loop %mk-st line0 line ...))))))

(define-syntax condu
  (syntax-rules ()
    ((_ line0 line ...)
     (lambda (%mk-st)
       (suspend (%mk-ifa %mk-ifu-loop %mk-st line0 line ...))))))

;; Goal -> Goal
(define (onceo g)
  (when (not (procedure? g))
    (raise-error (string-append "onceo: expected a goal, e.g. (== q 1), got " (value->string g))))
  (condu (g)))

;; ---------------------------------------------------------------------------
;; Constraints.

;; Type tags, in faster-miniKanren's reification order.
(define type-tags '(num str sym))
(define (type-pred tag)
  (cond ((eq? tag 'num) number?) ((eq? tag 'str) string?) (else symbol?)))

;; Tag -> (Term -> Goal)
(define (type-constraint tag)
  (let ((pred (type-pred tag)))
    (lambda (u)
      (lambda (st)
        (let ((term (walk u (%mk-state-S st))))
          (cond
            ((pred term) st)
            ((var? term)
             (let* ((c (lookup-c st term))
                    (T (c-T c)))
               (cond
                 ((eq? T tag) st)
                 ((not T) (set-c st term (c-with-T c tag)))
                 (else #f))))
            (else #f)))))))

(define numbero (type-constraint 'num))
(define stringo (type-constraint 'str))
(define symbolo (type-constraint 'sym))

(define (add-to-D st v d)
  (let ((c (lookup-c st v)))
    (set-c st v (c-with-D c (cons d (c-D c))))))

;; (Listof Association) -> Goal
(define (=/=* S+)
  (lambda (st)
    (let ((r (unify* S+ (%mk-state-S st))))
      (cond
        ((not r) st)
        ((null? (cdr r)) #f)
        (else
          ;; Attach to the first association's variables: every association must hold
          ;; for the constraint to fail.
          (let* ((added (cdr r))
                 (el (car added))
                 (st (add-to-D st (car el) added)))
            (if (var? (cdr el)) (add-to-D st (cdr el) added) st)))))))

;; Term, Term -> Goal
(define (=/= u v) (=/=* (list (cons u v))))

;; Term, Term -> Goal: term1 occurs nowhere in term2.
(define (absento term1 term2)
  (lambda (st)
    (let* ((term1 (walk term1 (%mk-state-S st)))
           (term2 (walk term2 (%mk-state-S st)))
           (st^ ((=/= term1 term2) st)))
      (and st^
           (cond
             ((pair? term2)
              (let ((st^^ ((absento term1 (car term2)) st^)))
                (and st^^ ((absento term1 (cdr term2)) st^^))))
             ((var? term2)
              (let* ((c (lookup-c st^ term2))
                     (A (c-A c)))
                (if (member term1 A)
                    st^
                    (set-c st^ term2 (c-with-A c (cons term1 A))))))
             (else st^))))))

;; (X, Acc -> Acc | #f), Acc, (Listof X) -> Acc | #f
(define (and-foldl proc init lst)
  (if (null? lst)
      init
      (let ((res (proc (car lst) init)))
        (and res (and-foldl proc res (cdr lst))))))

;; Term, Term -> Goal
(define (== u v)
  (lambda (st)
    (let ((r (unify u v (%mk-state-S st))))
      (and r
           (let ((C (%mk-state-C st)))
             (if (= (%mk-map-size C) 0)
                 ;; No constraints anywhere: nothing to re-check.
                 (%mk-state (car r) C)
                 (and-foldl update-constraints (%mk-state (car r) C) (cdr r))))))))

;; Re-check the constraints of a var that just got a value.
(define (update-constraints a st)
  (let ((old-c (lookup-c st (car a))))
    (if (c-empty? old-c)
        st
        (let ((st (remove-c (car a) st)))
          (and-foldl (lambda (op st) (op st)) st
                     (append
                       (if (c-T old-c)
                           (list ((type-constraint (c-T old-c)) (cdr a)))
                           '())
                       (map (lambda (atom) (absento atom (cdr a))) (c-A old-c))
                       (map =/=* (c-D old-c))))))))

(define-syntax project
  (syntax-rules ()
    ((_ (x ...) g g* ...)
     (lambda (%mk-st)
       (let ((x (walk* x (%mk-state-S %mk-st))) ...)
         ((fresh () g g* ...) %mk-st))))))

(define succeed (== #f #f))
(define fail (== #f #t))

;; ---------------------------------------------------------------------------
;; Reification.

(define (%mk-reify x)
  (lambda (st)
    (if (= (%mk-map-size (%mk-state-C st)) 0)
        ;; No constraints: the answer is the walked term with its fresh vars named.
        (let ((v (walk* x (%mk-state-S st))))
          (walk* v (reify-S v empty-S)))
        ((%mk-reify-constrained x) st))))

(define (%mk-reify-constrained x)
  (lambda (st)
    (let* ((S (%mk-state-S st))
           (v (walk* x S))
           (R (reify-S v empty-S))
           (relevant (term-vars v))
           (T (extract-T st relevant))
           (D (extract-D st relevant))
           (A (extract-A st relevant))
           (D (filter (all-relevant? relevant) D))
           (A (filter (all-relevant? relevant) A))
           (D^ (rem-subsumed d-subsumed-by?
                             (filter (lambda (d)
                                       (not (or (d-subsumed-by-T? d st)
                                                (d-subsumed-by-A? d A st))))
                                     D)))
           (A^ (rem-subsumed a-subsumed-by?
                             (filter (lambda (a)
                                       (not (or (absento-rhs-atomic? a st)
                                                (absento-rhs-occurs-lhs? a st))))
                                     A))))
      (form (walk* v R) (walk* D^ R) (walk* T R) (walk* A^ R)))))

;; Term -> (Listof Var), without duplicates
(define (term-vars term) (%mk-term-vars term '()))

(define (%mk-term-vars term acc)
  (cond
    ((var? term) (if (%mk-memvar term acc) acc (cons term acc)))
    ((pair? term) (%mk-term-vars (cdr term) (%mk-term-vars (car term) acc)))
    (else acc)))

(define (%mk-memvar v vs)
  (cond ((null? vs) #f) ((var-eq? v (car vs)) #t) (else (%mk-memvar v (cdr vs)))))

(define (all-relevant? relevant)
  (lambda (t) (let ((r (%mk-all-in? (term-vars t) relevant))) r)))

;; Loops are top-level functions with their state as arguments: Steel 0.8.3 never frees
;; a named let's (or an inner recursive define's) closure, nor what it captures.
(define (%mk-all-in? vs relevant)
  (cond ((null? vs) #t)
        ((%mk-memvar (car vs) relevant) (%mk-all-in? (cdr vs) relevant))
        (else #f)))

;; For each tag, (tag var ...) of the relevant vars with that type.
(define (extract-T st relevant)
  (map (lambda (tag)
         (cons tag (filter (lambda (x) (eq? (c-T (lookup-c st x)) tag)) relevant)))
       type-tags))

(define (filter-map-list f lst)
  (if (null? lst)
      '()
      (let ((r (f (car lst))))
        (if r (cons r (filter-map-list f (cdr lst))) (filter-map-list f (cdr lst))))))

(define (append-map-list f lst)
  (if (null? lst) '() (append (f (car lst)) (append-map-list f (cdr lst)))))

(define (extract-D st relevant)
  (let ((S (%mk-state-S st)))
    (append-map-list
      (lambda (x)
        (filter-map-list
          (lambda (S+)
            (let ((r (unify* S+ S)))
              (and r (walk* (cdr r) S))))
          (c-D (lookup-c st x))))
      relevant)))

(define (extract-A st relevant)
  (let ((S (%mk-state-S st)))
    (append-map-list
      (lambda (x)
        (map (lambda (a-lhs) (cons (walk* a-lhs S) x)) (c-A (lookup-c st x))))
      relevant)))

(define (var-type x st)
  (let ((t (c-T (lookup-c st x)))) (if t t %mk-unbound)))

(define (absento-rhs-atomic? a st)
  (not (and (var? (cdr a)) (unbound? (var-type (cdr a) st)))))

(define (absento-rhs-occurs-lhs? a st)
  (occurs-check (cdr a) (car a) (%mk-state-S st)))

(define (any-of pred lst)
  (cond ((null? lst) #f) ((pred (car lst)) #t) (else (any-of pred (cdr lst)))))

(define (d-subsumed-by-A? d A st)
  (any-of (lambda (a)
            (and (not (absento-rhs-atomic? a st))
                 (d-subsumed-by? d (list a))))
          A))

(define (d-subsumed-by-T? d st)
  (any-of (lambda (pr) (not (var-types-match? (car pr) (cdr pr) st))) d))

(define (var-types-match? t1 t2 st)
  (or (unbound? (var-type t1 st))
      (if (var? t2)
          (or (unbound? (var-type t2 st))
              (eq? (var-type t1 st) (var-type t2 st)))
          ((type-pred (var-type t1 st)) t2))))

(define (rem-subsumed subsumed-by? el*) (%mk-rem-subsumed subsumed-by? el* '()))

(define (%mk-by-one-of? subsumed-by? el els) (any-of (lambda (el2) (subsumed-by? el el2)) els))

(define (%mk-rem-subsumed subsumed-by? el* result)
  (cond
    ((null? el*) result)
    ((or (%mk-by-one-of? subsumed-by? (car el*) (cdr el*))
         (%mk-by-one-of? subsumed-by? (car el*) result))
     (%mk-rem-subsumed subsumed-by? (cdr el*) result))
    (else (%mk-rem-subsumed subsumed-by? (cdr el*) (cons (car el*) result)))))

(define (a-subsumed-by? t1 t2)
  (and (var-eq? (cdr t1) (cdr t2)) (member* (car t2) (car t1))))

(define (member* u v)
  (cond
    ((equal? u v) #t)
    ((pair? v) (or (member* u (car v)) (member* u (cdr v))))
    (else #f)))

;; d1 is subsumed by d2 when d2's associations already hold under d1's.
(define (d-subsumed-by? d1 d2)
  (let ((r1 (unify* d1 empty-S)))
    (and r1
         (let ((r2 (unify* d2 (car r1))))
           (and r2 (null? (cdr r2)))))))

;; Term, Subst -> Subst naming each fresh var _.n in order of appearance.
(define reify-S %mk-reify-s)

;; Formatting.

(define (form v D T A)
  (let* ((ft (filter-map-list
               (lambda (p) (and (not (null? (cdr p))) (cons (car p) (sort-lex (cdr p)))))
               T))
         (fd (sort-lex (map sort-d D)))
         (fa (sort-lex A))
         (fd (if (null? fd) fd (list (cons '=/= (map drop-dot-list fd)))))
         (fa (if (null? fa) fa (list (cons 'absento (drop-dot-list fa))))))
    (if (and (null? fd) (null? ft) (null? fa))
        v
        (append (list v) fd ft fa))))

(define (drop-dot-list X) (map (lambda (t) (list (car t) (cdr t))) X))

(define (sort-d d)
  (merge-sort (lambda (x y) (lex<=? (car x) (car y))) (map sort-pr d)))

(define (reified-var? r)
  (and (symbol? r)
       (let ((s (symbol->string r)))
         (and (> (string-length s) 0) (char=? (string-ref s 0) #\_)))))

(define (symbol-less? a b) (string<? (symbol->string a) (symbol->string b)))

(define (sort-pr pr)
  (let ((l (car pr)) (r (cdr pr)))
    (cond
      ((not (reified-var? r)) pr)
      ((and (symbol? l) (symbol-less? r l)) (cons r l))
      (else pr))))

(define (sort-lex ls) (merge-sort lex<=? ls))

;; A stable merge sort (list-sort in faster-miniKanren's hosts is stable).
(define (merge-sort less-eq? ls)
  (if (or (null? ls) (null? (cdr ls)))
      ls
      (let ((halves (%mk-split ls ls '())))
        (%mk-merge less-eq? (merge-sort less-eq? (car halves)) (merge-sort less-eq? (cdr halves))))))

(define (%mk-merge less-eq? a b)
  (cond
    ((null? a) b)
    ((null? b) a)
    ((less-eq? (car a) (car b)) (cons (car a) (%mk-merge less-eq? (cdr a) b)))
    (else (cons (car b) (%mk-merge less-eq? a (cdr b))))))

(define (%mk-split slow fast front)
  (if (or (null? fast) (null? (cdr fast)))
      (cons (reverse front) slow)
      (%mk-split (cdr slow) (cddr fast) (cons (car slow) front))))

;; The order of atomic types, then #f, #t, (), pairs; other host values sort last by
;; their printed form (faster-miniKanren has none of those).
(define (type-index v)
  (cond
    ((number? v) 0)
    ((string? v) 1)
    ((symbol? v) 2)
    ((eq? v #f) 3)
    ((eq? v #t) 4)
    ((null? v) 5)
    ((pair? v) 6)
    (else 7)))

(define (compare-atoms a b less?)
  (cond ((equal? a b) '=) ((less? a b) '<) (else '>)))

(define (lex-compare x y)
  (let ((ix (type-index x)) (iy (type-index y)))
    (cond
      ((< ix iy) '<)
      ((> ix iy) '>)
      ((= ix 0) (cond ((= x y) '=) ((< x y) '<) (else '>)))
      ((= ix 1) (compare-atoms x y string<?))
      ((= ix 2) (compare-atoms (symbol->string x) (symbol->string y) string<?))
      ((= ix 6)
       (let ((r (lex-compare (car x) (car y))))
         (if (eq? r '=) (lex-compare (cdr x) (cdr y)) r)))
      ((= ix 7) (compare-atoms (to-string x) (to-string y) string<?))
      (else '=))))

(define (lex<=? x y)
  (let ((r (lex-compare x y))) (or (eq? r '<) (eq? r '=))))

;; ---------------------------------------------------------------------------
;; Helpers for goals over host predicates (lib/relations.scm).

;; (Listof State | #f) -> SearchStream, in list order.
(define (%mk-stream-of states)
  (cond
    ((null? states) #f)
    ((not (car states)) (%mk-stream-of (cdr states)))
    (else (let ((st (car states)) (rest (cdr states)))
            (%mk-mplus st (suspend (%mk-stream-of rest)))))))

;; State, (Listof Term), (Listof (Listof Term)) -> SearchStream:
;; one answer per row, unifying the terms with the row's values (a finite disjunction).
(define (%mk-disj-list st terms rows)
  (%mk-stream-of
    (map (lambda (row) ((== terms row) st)) rows)))
