;; miniKanren core: unification, search order, run forms, committed choice.
;; Expected answers and their order are faster-miniKanren's.

(defrel (appendo l s out)
  (conde
    ((== '() l) (== s out))
    ((fresh (a d res)
       (== `(,a . ,d) l)
       (== `(,a . ,res) out)
       (appendo d s res)))))

(test "== binds" (run 1 (q) (== 5 q)) '(5))
(test "== both ways" (run* (q) (== q 'tea) (== 'tea q)) '(tea))
(test "== clash fails" (run* (q) (== q 1) (== q 2)) '())
(test "1 and 1.0 differ" (run* (q) (== q 1) (== q 1.0)) '())
(test "strings unify by content" (run* (q) (== q "mug") (== "mug" q)) '("mug"))
(test "fresh query stays fresh" (run* (q) succeed) '(_.0))
(test "fail has no answers" (run* (q) fail) '())
(test "conde answers in order" (run* (q) (conde ((== 5 q)) ((== 6 q)))) '(5 6))
(test "conde after fresh"
  (run* (q) (fresh (a d) (conde ((== 5 a)) ((== 6 d))) (== `(,a . ,d) q)))
  '((5 . _.0) (_.0 . 6)))
(test "fresh vars reify in order of appearance"
  (run* (q) (fresh (x y z) (== q (list z x y z))))
  '((_.0 _.1 _.2 _.0)))
(test "improper list terms"
  (run* (q) (fresh (x y) (== q `(a ,x . ,y))))
  '((a _.0 . _.1)))
(test "a pair of one var with itself" (run* (q) (fresh (a) (== `(,a . ,a) q))) '((_.0 . _.0)))
(test "occurs check" (run* (q) (== q (list q))) '())
(test "occurs check through a chain"
  (run* (q) (fresh (x y) (== x (list y)) (== y (list x)))) '())
(test "nested structures unify"
  (run* (q) (fresh (x y) (== `(1 (2 ,x) . ,y) `(1 (2 3) 4 5)) (== q (list x y))))
  '((3 (4 5))))

(test "appendo forward" (run* (q) (appendo '(a b c) '(d e) q)) '((a b c d e)))
(test "appendo first argument" (run* (q) (appendo q '(d e) '(a b c d e))) '((a b c)))
(test "appendo second argument" (run* (q) (appendo '(a b c) q '(a b c d e))) '((d e)))
(test "appendo splits a list, run over two variables"
  (run* (x y) (appendo x y '(1 2 3 4)))
  '((() (1 2 3 4)) ((1) (2 3 4)) ((1 2) (3 4)) ((1 2 3) (4)) ((1 2 3 4) ())))
(test "appendo all fresh: the interleaving order"
  (run 5 (q) (fresh (l s out) (appendo l s out) (== `(,l ,s ,out) q)))
  '((() _.0 _.0)
    ((_.0) _.1 (_.0 . _.1))
    ((_.0 _.1) _.2 (_.0 _.1 . _.2))
    ((_.0 _.1 _.2) _.3 (_.0 _.1 _.2 . _.3))
    ((_.0 _.1 _.2 _.3) _.4 (_.0 _.1 _.2 _.3 . _.4))))
(test "run n stops at n" (length (run 3 (q) (fresh (a b) (appendo a b q)))) 3)
(test "run 0" (run 0 (q) (== q 1)) '())
(test "run three variables" (run* (a b c) (== a 1) (== c 3)) '((1 _.0 3)))

(defrel (nevero) (conde ((nevero))))
(defrel (alwayso) (conde (succeed) ((alwayso))))
(test "an infinite branch does not starve the other" (run 1 (q) (conde ((nevero)) ((== q 'ok)))) '(ok))
(test "alwayso succeeds forever" (run 3 (q) (alwayso)) '(_.0 _.0 _.0))
(test "interleaving takes from both branches"
  (run 4 (q) (conde ((alwayso) (== q 'a)) ((alwayso) (== q 'b))))
  '(a b a b))

(defrel (caro p a) (fresh (d) (== (cons a d) p)))
(test "defrel with one goal" (run* (q) (caro '(a b) q)) '(a))

(test "conda commits to the first line that succeeds"
  (run* (q) (conda ((== q 1)) ((== q 2)))) '(1))
(test "conda keeps every answer of the chosen line"
  (run* (q) (conda ((conde ((== q 1)) ((== q 2)))) ((== q 3)))) '(1 2))
(test "conda falls through failing lines"
  (run* (q) (conda (fail (== q 1)) ((== q 2)))) '(2))
(test "conda runs the rest of a line"
  (run* (q) (fresh (x) (conda ((== x 1) (== q (list x 'one))) ((== q 'other))))) '((1 one)))
(test "condu keeps one answer of the chosen line"
  (run* (q) (condu ((conde ((== q 1)) ((== q 2)))) ((== q 3)))) '(1))
(test "onceo" (run* (q) (onceo (conde ((== q 'x)) ((== q 'y))))) '(x))
(test "onceo of an infinite goal terminates" (run* (q) (onceo (alwayso))) '(_.0))
(test "project grounds its variables"
  (run* (q) (fresh (x) (== x 5) (project (x) (== q (* x x)))))
  '(25))

;; The names a macro introduces must not capture user variables of the same name.
(define st 'user-st)
(define r 'user-r)
(test "hygiene: st" (run* (q) (== q st)) '(user-st))
(test "hygiene: r" (run* (q) (== q r)) '(user-r))
(test "hygiene: run over x y" (run* (x y) (== x 1) (== y 2)) '((1 2)))

(test "run* of appendo on a 10-element list has 11 answers"
  (length (run* (x y) (appendo x y '(0 1 2 3 4 5 6 7 8 9))))
  11)

;; The Reasoned Schemer (2nd edition) writes the query variable without parentheses.
(test "run* q" (run* q (conde ((== 'olive q)) ((== 'oil q)))) '(olive oil))
(test "run 1 q" (run 1 q (fresh (x) (== `(,x r) q))) '((_.0 r)))
(test "run* x with a failing line" (run* x (conde ((== 'olive x) fail) ((== 'oil x)))) '(oil))
