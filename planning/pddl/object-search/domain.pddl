; The object-search contingent domain of kbsearch (after the paper's Section IV).
;
; The hidden state is which candidate scene is the true world: the problem
; says (oneof (scene s1) ... (scene sk)) and ties to each scene, with clauses,
; which edges are open and which observation tokens would be seen.
;
;   navigate          move along an edge between waypoints; it must be open in
;                     every scene still possible on the branch (the planner
;                     must know it is open)
;   sense-view-cone   capture at an inspection point
;   observe-face      look for a face from a waypoint and branch on whether it
;                     is seen: a token stands for a face seen from a waypoint
;   locate            the target is located: every scene still possible holds it
;                     at one candidate place (the planner must know target-at)
;
; The goal is every inspection point sensed (the paper's), or that or the target
; located (the knowledge goal: a branch ends as soon as its observations have
; told the target's place).
; Costs are travel times in seconds (a capture costs its 1 s dwell). A way's time
; depends on its direction: it counts the turns from the yaw the robot sets off
; with and to the yaw of the inspection point it comes to.
(define (domain object-search)
  (:requirements :strips :typing :negative-preconditions :disjunctive-preconditions
                 :action-costs)
  (:types waypoint edge token scene candidate)
  (:predicates
    (at ?w - waypoint)
    (connects ?e - edge ?from - waypoint ?to - waypoint)
    (open ?e - edge)
    (inspection-point ?w - waypoint)
    (sensed ?w - waypoint)
    (visible-from ?t - token ?w - waypoint)
    (seen ?t - token)
    (scene ?s - scene)
    (target-at ?c - candidate)
    (located))
  (:functions (travel-time ?e - edge ?from - waypoint ?to - waypoint) - number
               (total-cost) - number)

  (:action navigate
    :parameters (?e - edge ?from - waypoint ?to - waypoint)
    :precondition (and (at ?from) (connects ?e ?from ?to) (open ?e))
    :effect (and (not (at ?from)) (at ?to) (increase (total-cost) (travel-time ?e ?from ?to))))

  (:action sense-view-cone
    :parameters (?w - waypoint)
    :precondition (and (at ?w) (inspection-point ?w))
    :effect (and (sensed ?w) (increase (total-cost) 1)))

  (:action observe-face
    :parameters (?t - token ?w - waypoint)
    :precondition (and (at ?w) (visible-from ?t ?w))
    :observe (seen ?t))

  (:action locate
    :parameters (?c - candidate)
    :precondition (target-at ?c)
    :effect (located)))
