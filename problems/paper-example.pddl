; The worked example of the paper (eq. 9-10, Fig. 3, Table I).
; Initial: B0 = (0,3,0), P0 = (1,0,2,0)  -- b1 on p1; b2 on p3; b3 on b2.
; Goal:    BG = (0,0,1), PG = (0,3,2,0)  -- b3 on p2 with b1 on it; b2 stays on p3.
; Expected optimal plan: MOVE(b3,b2,p2), MOVE(b1,p1,b3).
(define (problem paper-example)
  (:domain blockworld)
  (:objects b1 b2 b3 - block
            p1 p2 p3 p4 - place
            green cyan red - colour)
  (:init (above p1 b1) (above p3 b2) (above b2 b3)
         (free b1) (free b3) (free p2) (free p4)
         (has-colour b1 green) (has-colour b2 cyan) (has-colour b3 red))
  (:goal (and (above p2 b3) (above b3 b1) (above p3 b2)
              (free b1) (free b2) (free p1) (free p4))))
