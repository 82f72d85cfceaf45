(DEFINE (DOMAIN GRIPPER-UPPER)
  (:REQUIREMENTS :STRIPS :TYPING)
  (:TYPES ROOM BALL GRIPPER)
  (:PREDICATES (AT-ROBBY ?R - ROOM) (AT ?B - BALL ?R - ROOM)
               (FREE ?G - GRIPPER) (CARRY ?B - BALL ?G - GRIPPER))
  (:ACTION MOVE
    :PARAMETERS (?FROM ?TO - ROOM)
    :PRECONDITION (AT-ROBBY ?FROM)
    :EFFECT (AND (AT-ROBBY ?TO) (NOT (AT-ROBBY ?FROM))))
  (:Action Pick_Up
    :Parameters (?B - Ball ?R - Room ?G - Gripper)
    :Precondition (And (At ?B ?R) (At-Robby ?R) (Free ?G))
    :Effect (And (Carry ?B ?G) (Not (At ?B ?R)) (Not (Free ?G)))))
