; ADL constructs: either, constants, equality, or, imply, exists, forall, when,
; universal effects and a derived predicate. Comments sit anywhere.
(define (domain Briefcase-ADL)   ; mixed-case name
  (:requirements :adl :derived-predicates)
  (:types object                 ; a type named object
          portable place - object
          thing - (either portable place))
  (:constants home - place)
  (:predicates (at ?x - (either portable place) ?l - place)
               (in ?p - portable)
               (reachable ?from ?to - place)
               (road ?from ?to - place)
               (visited ?l - place))
  (:derived (reachable ?from ?to - place)
    (or (road ?from ?to)
        (exists (?via - place) (and (road ?from ?via) (reachable ?via ?to)))))
  (:action move-briefcase
    :parameters (?from ?to - place)
    :precondition (and (not (= ?from ?to)) (reachable ?from ?to)
                       (imply (visited ?to) (at ?to home)))
    :effect (and (visited ?to)
                 (forall (?p - portable)
                   (when (in ?p) (and (at ?p ?to) (not (at ?p ?from)))))))
  (:action put-in
    :parameters (?p - portable ?l - place)
    :precondition (forall (?q - portable) (or (= ?q ?p) (not (in ?q))))
    :effect (in ?p))
  (:action take-out
    :parameters (?p - portable)
    :precondition (in ?p)
    :effect (not (in ?p)))
  (:action noop :parameters () :precondition () :effect ()))
