;; Disequality, type and absento constraints, and how answers reify them.
;; Expected answers are faster-miniKanren's.

(test "=/= on a fresh var" (run* (q) (=/= 5 q)) '((_.0 (=/= ((_.0 5))))))
(test "=/= then ==" (run* (q) (=/= 3 q) (== q 3)) '())
(test "== then =/=" (run* (q) (== q 3) (=/= 3 q)) '())
(test "=/= then unify the two vars" (run* (q) (fresh (x y) (=/= x y) (== x y))) '())
(test "=/= violated later through values"
  (run* (q) (fresh (x y) (=/= x y) (== 3 x) (== 3 y))) '())
(test "=/= through a chain of vars"
  (run* (q) (fresh (x y z) (=/= x 4) (== y z) (== x y) (== z 4))) '())
(test "=/= of lists that can no longer be equal"
  (run* (q) (fresh (x y z) (=/= x y) (== x `(0 ,z 1)) (== y `(0 1 1)) (== z 0))) '(_.0))
(test "=/= of lists made equal"
  (run* (q) (fresh (x y z) (=/= x y) (== x `(0 ,z 1)) (== y `(0 1 1)) (== z 1))) '())
(test "=/= on a pair of vars reifies both"
  (run* (q) (fresh (x y) (=/= `(,x 1) `(2 ,y)) (== `(,x ,y) q)))
  '(((_.0 _.1) (=/= ((_.0 2) (_.1 1))))))
(test "=/= partly decided"
  (run* (q) (fresh (x y) (=/= `(,x 1) `(2 ,y)) (== x 2) (== `(,x ,y) q)))
  '(((2 _.0) (=/= ((_.0 1))))))
(test "=/= fully decided and satisfied"
  (run* (q) (fresh (x y) (=/= `(,x 1) `(2 ,y)) (== x 2) (== y 9) (== `(,x ,y) q)))
  '((2 9)))
(test "=/= of ground different values" (run* (q) (=/= 3 4)) '(_.0))
(test "=/= of ground equal values" (run* (q) (=/= 3 3)) '())
(test "two disequalities, sorted" (run* (q) (=/= 4 q) (=/= 3 q))
  '((_.0 (=/= ((_.0 3)) ((_.0 4))))))
(test "a repeated disequality reifies once" (run* (q) (=/= q 5) (=/= 5 q))
  '((_.0 (=/= ((_.0 5))))))
(test "disequality between two fresh vars"
  (run* (q) (fresh (x y) (== `(,x ,y) q) (=/= y x)))
  '(((_.0 _.1) (=/= ((_.0 _.1))))))
(test "the stronger disequality subsumes the weaker"
  (run* (q) (fresh (x y) (== `(,x ,y) q) (=/= `(,x ,y) `(5 6)) (=/= x 5)))
  '(((_.0 _.1) (=/= ((_.0 5))))))
(test "dotted disequality"
  (run* (q) (fresh (a d) (== `(,a . ,d) q) (=/= q `(5 . 6)) (== a 5)))
  '(((5 . _.0) (=/= ((_.0 6))))))
(test "disequality on irrelevant vars is dropped"
  (run* (q) (fresh (a) (=/= q 'x) (=/= a 'y) (== q 'z)))
  '(z))
(test "=/= #f" (run 1 (q) (=/= q #f)) '((_.0 (=/= ((_.0 #f))))))
(test "numbers, then (), then pairs in reified disequalities"
  (run 1 (q) (=/= q '()) (=/= q '(foo)) (=/= q 5))
  '((_.0 (=/= ((_.0 5)) ((_.0 ())) ((_.0 (foo)))))))
(test "lexicographic sorting inside a disequality"
  (run 1 (q p r) (=/= `(,q ,q) `(,p ,r)))
  '(((_.0 _.1 _.2) (=/= ((_.0 _.1) (_.0 _.2))))))

(defrel (rembero x ls out)
  (conde
    ((== '() ls) (== '() out))
    ((fresh (a d res)
       (== `(,a . ,d) ls)
       (rembero x d res)
       (conde
         ((== a x) (== out res))
         ((=/= a x) (== `(,a . ,res) out)))))))
(test "rembero with =/= has one answer" (run* (q) (rembero 'a '(a b a c) q)) '((b c)))
(test "rembero refuses a wrong output" (run* (q) (rembero 'a '(a b c) '(a b c))) '())

(test "symbolo" (run* (q) (symbolo q)) '((_.0 (sym _.0))))
(test "numbero" (run* (q) (numbero q)) '((_.0 (num _.0))))
(test "stringo" (run* (q) (stringo q)) '((_.0 (str _.0))))
(test "symbolo accepts a symbol" (run* (q) (symbolo q) (== 'tag q)) '(tag))
(test "symbolo rejects a number" (run* (q) (symbolo q) (== 5 q)) '())
(test "numbero rejects a symbol afterwards" (run* (q) (== q 'x) (numbero q)) '())
(test "two types clash" (run* (q) (symbolo q) (numbero q)) '())
(test "types reify sorted: num before sym"
  (run* (q) (fresh (x y) (== q (cons x y)) (symbolo x) (numbero y) (=/= x 'a)))
  '(((_.0 . _.1) (=/= ((_.0 a))) (num _.1) (sym _.0))))
(test "a disequality between different types is dropped"
  (run* (q) (fresh (a b) (=/= a b) (symbolo a) (numbero b) (== `(,a ,b) q)))
  '(((_.0 _.1) (num _.1) (sym _.0))))
;; A disequality over two variables is a disjunction: `x` may still be the symbol z as long as
;; `y` is not 6, so a `symbolo` on `x` keeps it (faster-miniKanren's answers, whichever order
;; the goals come in); only a disjunct that cannot hold (a symbol is never 6) removes it.
(test "symbolo keeps a two-variable disequality with a symbol"
  (run* (q) (fresh (x y) (symbolo x) (=/= (list x y) '(z 6)) (== q (list x y))))
  '(((_.0 _.1) (=/= ((_.0 z) (_.1 6))) (sym _.0))))
(test "symbolo after the disequality keeps it too"
  (run* (q) (fresh (x y) (=/= (list x y) '(z 6)) (symbolo x) (== q (list x y))))
  '(((_.0 _.1) (=/= ((_.0 z) (_.1 6))) (sym _.0))))
(test "the disequality kept with the other variable typed"
  (run* (q) (fresh (x y) (numbero y) (symbolo x) (=/= (list x y) '(z 6)) (== q (list x y))))
  '(((_.0 _.1) (=/= ((_.0 z) (_.1 6))) (num _.1) (sym _.0))))
(test "the disequality kept against a third variable"
  (run* (q) (fresh (x y w) (symbolo x) (=/= (list x y) (list 'z w)) (== q (list x y w))))
  '(((_.0 _.1 _.2) (=/= ((_.0 z) (_.1 _.2))) (sym _.0))))
(test "a symbol other variable can never be 6: the disequality goes"
  (run* (q) (fresh (x y) (=/= (list x y) '(z 6)) (symbolo x) (symbolo y) (== q (list x y))))
  '(((_.0 _.1) (sym _.0 _.1))))
(test "a conde of the two halves gives two answers"
  (run* (q) (fresh (x y) (symbolo x) (conde ((=/= x 'z)) ((=/= y 6))) (== q (list x y))))
  '(((_.0 _.1) (=/= ((_.0 z))) (sym _.0)) ((_.0 _.1) (=/= ((_.1 6))) (sym _.0))))
(test "several vars of one type"
  (run* (q) (fresh (a b) (numbero a) (numbero b) (== q (list b a))))
  '(((_.0 _.1) (num _.0 _.1))))

(test "absento on a fresh var" (run* (q) (absento 'foo q)) '((_.0 (absento (foo _.0)))))
(test "absento of itself" (run* (q) (absento q q)) '())
(test "absento found later" (run* (q) (absento 5 q) (== q `(6 (5)))) '())
(test "absento found first" (run* (q) (== q `(5 6)) (absento 5 q)) '())
(test "absento pushed into a pair"
  (run* (q) (fresh (a b) (absento 5 a) (absento 5 b) (== `(,a . ,b) q)))
  '(((_.0 . _.1) (absento (5 _.0) (5 _.1)))))
(test "absento of a symbol on a symbol becomes =/="
  (run* (q) (absento 'tag q) (symbolo q))
  '((_.0 (=/= ((_.0 tag))) (sym _.0))))
(test "absento of a symbol on a number is dropped" (run* (q) (numbero q) (absento 'tag q))
  '((_.0 (num _.0))))
(test "two absentos, sorted" (run* (q) (absento 6 q) (absento 5 q))
  '((_.0 (absento (5 _.0) (6 _.0)))))
(test "absento with a list as the first argument"
  (run* (q) (absento '(3 4) q)) '((_.0 (absento ((3 4) _.0)))))
(test "absento of a var in a ground term"
  (run* (q) (absento q `(3 . (4 . 5))))
  '((_.0 (=/= ((_.0 3)) ((_.0 4)) ((_.0 5)) ((_.0 (3 4 . 5))) ((_.0 (4 . 5)))))))
(test "absento subsumes a disequality"
  (run* (q) (fresh (a b) (absento a b) (=/= a b) (== `(,a ,b) q)))
  '(((_.0 _.1) (absento (_.0 _.1)))))
(test "absento subsumed by a smaller absento"
  (run* (q) (absento 3 q) (absento '(3 4) q))
  '((_.0 (absento (3 _.0)))))
(test "absento satisfied by the occurs check"
  (run* (q) (fresh (x y z) (== (list x y z) q) (absento (list x y z) x)))
  '((_.0 _.1 _.2)))
