; :action-costs as the IPC writes them.
(define (domain transport-costs)
  (:requirements :typing :action-costs)
  (:types location vehicle - object)
  (:predicates (road ?a ?b - location) (at ?v - vehicle ?l - location))
  (:functions (road-length ?a ?b - location) - number
              (total-cost) - number)
  (:action drive
    :parameters (?v - vehicle ?a ?b - location)
    :precondition (and (at ?v ?a) (road ?a ?b))
    :effect (and (not (at ?v ?a)) (at ?v ?b)
                 (increase (total-cost) (road-length ?a ?b))))
  (:action honk
    :parameters (?v - vehicle)
    :effect (increase (total-cost) 1)))
