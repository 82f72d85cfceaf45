; A partial goal: only b1 on b3 and b2 on p2 are asked for; where b3 ends up is left open.
; S(x) entries the goal does not fix are not counted by the heuristic.
(define (problem partial-goal)
  (:domain blockworld)
  (:objects b1 b2 b3 - block p1 p2 p3 - place)
  (:init (above p1 b1) (above b1 b2) (above b2 b3)
         (free b3) (free p2) (free p3))
  (:goal (and (above b3 b1) (above p2 b2))))
