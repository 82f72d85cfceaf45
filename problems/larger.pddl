; A larger one: 8 blocks on 4 places, two towers to rebuild in reverse order.
; Initial: p1: b1 b2 b3 b4   p2: b5 b6 b7 b8   p3, p4 free   (bottom to top)
; Goal:    p3: b4 b3 b2 b1   p4: b8 b7 b6 b5
(define (problem larger)
  (:domain blockworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 - block p1 p2 p3 p4 - place
            red green blue yellow - colour)
  (:init (above p1 b1) (above b1 b2) (above b2 b3) (above b3 b4)
         (above p2 b5) (above b5 b6) (above b6 b7) (above b7 b8)
         (free b4) (free b8) (free p3) (free p4)
         (has-colour b1 red) (has-colour b2 green) (has-colour b3 blue) (has-colour b4 yellow)
         (has-colour b5 red) (has-colour b6 green) (has-colour b7 blue) (has-colour b8 yellow))
  (:goal (and (above p3 b4) (above b4 b3) (above b3 b2) (above b2 b1)
              (above p4 b8) (above b8 b7) (above b7 b6) (above b6 b5))))
