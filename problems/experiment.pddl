; The paper's experiment (Fig. 6, Table II), as reconstructed in the reading notes: Fig. 6
; itself is an image missing from the text. Blocks are numbered left to right, bottom to top.
; Initial: p1: b1 b4 b7 b9   p2: b2 b5 b8   p3: b3 b6   p4, p5 free   (bottom to top)
; Goal:    p1: b1 b4   p2: b2 b5 b7   p3: b3   p4: b6 b9   p5: b8
; Optimal plans have 4 moves; the paper's order is: place green b6 on p4, stack pink b9 on
; b6, place cyan b8 on p5, stack grey b7 on orange b5.
(define (problem experiment)
  (:domain blockworld)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 - block
            p1 p2 p3 p4 p5 - place
            yellow blue purple orange green grey cyan pink - colour)
  (:init (above p1 b1) (above b1 b4) (above b4 b7) (above b7 b9)
         (above p2 b2) (above b2 b5) (above b5 b8)
         (above p3 b3) (above b3 b6)
         (free b9) (free b8) (free b6) (free p4) (free p5)
         (has-colour b1 yellow) (has-colour b2 blue) (has-colour b3 purple)
         (has-colour b4 yellow) (has-colour b5 orange) (has-colour b6 green)
         (has-colour b7 grey) (has-colour b8 cyan) (has-colour b9 pink))
  (:goal (and (above p1 b1) (above b1 b4)
              (above p2 b2) (above b2 b5) (above b5 b7)
              (above p3 b3)
              (above p4 b6) (above b6 b9)
              (above p5 b8))))
