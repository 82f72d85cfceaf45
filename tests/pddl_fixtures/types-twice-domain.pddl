; A type listed first without a parent and again under one, as IPC-2006 Storage does.
(define (domain types-twice)
  (:requirements :typing)
  (:types surface area - object
          crate area - surface)
  (:predicates (on ?c - crate ?a - area)))
