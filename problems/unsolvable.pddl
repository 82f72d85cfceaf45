; Unsolvable: one place only, and the tower b1 b2 (bottom to top) must become b2 b1.
; With nowhere to put a block down, no move is even applicable: A* proves it by exhausting
; the reachable states.
(define (problem unsolvable)
  (:domain blockworld)
  (:objects b1 b2 - block p1 - place)
  (:init (above p1 b1) (above b1 b2) (free b2))
  (:goal (and (above p1 b2) (above b2 b1))))
