(define (domain undeclared)
  (:requirements :strips)
  (:types item)
  (:predicates (p ?x - item) (q ?x - item))
  (:functions (total-cost))
  (:action a
    :parameters (?x ?y - item)
    :precondition (and (not (p ?x)) (= ?x ?y) (or (q ?x) (q ?y)))
    :effect (and (when (q ?x) (p ?x)) (increase (total-cost) 1))))
