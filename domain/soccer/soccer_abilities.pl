:- module(soccer_abilities,
          [ body_ability/2,         % ?Action, ?Types
            body_name/2,            % ?Action, ?Ability
            required_abilities/2    % +Dom, -Required
          ]).
:- use_module(library(lists)).
:- use_module(library(apply)).

/** <module> What the soccer controller sends to the basic agent

The basic agent declares its abilities once, in its ability table
(agent_cpp/src/ability_table.cpp), and publishes the table on the
blackboard. The controller's side is the soccer domain's primitive
actions that are sent to the body (every prim_action but the bookkeeping
ones, `actor(A, none)`); body_ability/2 adds the types of their
arguments as sent (after soccer_env's renaming of the pass modes).
When the soccer environment attaches it checks them against the body's
table (blackboard_env's `abilities(Required)` option), so that a
mismatch stops the agent before the game, naming the ability.
*/

%!  body_ability(?Action, ?Types) is nondet.
%
%   Action (a template, actor first) is sent to the body with the other
%   arguments of these types (`number`, `point`, `atom`).
body_ability(directPass(_, _, _), [number, atom]).
body_ability(kickTo(_, _, _), [point, number]).
body_ability(dribbleKick(_, _, _), [point, number]).
body_ability(goalShot(_), []).
body_ability(moveToPos(_, _), [point]).
body_ability(getOpen(_, _), [point]).
body_ability(receivePass(_), []).
body_ability(intercept(_), []).
body_ability(holdBall(_), []).
body_ability(holdBall(_, _), [number]).
body_ability(holdBall(_, _, _), [number, point]).

%!  required_abilities(+Dom, -Required) is det.
%
%   `ability(Name, Types)` for every primitive action of the domain module
%   Dom that is sent to the body, sorted; Types from body_ability/2, or
%   `any` for each argument of an action it does not list.
required_abilities(Dom, Required) :-
    findall(ability(Name, Types),
            ( catch(Dom:prim_action(A), _, fail),
              callable(A),
              \+ bookkeeping(Dom, A),
              compound(A),
              compound_name_arity(A, Name0, Arity),
              ( body_name(Name0, Name) -> true ; Name = Name0 ),
              types(A, Arity, Types) ),
            Required0),
    sort(Required0, Required).

%!  body_name(?Action, ?Ability) is semidet.
%
%   A domain action that the body runs as another of its abilities: the
%   same motion, told apart only in how the controller waits for it.

body_name(getOpen, moveToPos).
body_name(dribbleKick, kickTo).

bookkeeping(Dom, A) :-
    catch(Dom:actor(A, Ag), _, fail),
    Ag == none,
    !.

types(A, _, Types) :-
    body_ability(A, Types),
    !.
types(_, Arity, Types) :-
    K is Arity - 1,
    length(Types, K),
    maplist(=(any), Types).
