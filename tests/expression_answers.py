"""The expression exercise that most tests type into, and answers to it as a student types
them, in one place: exercise 5.1, the kinetic energy of a counterbalanced link 2 (the chapter's
rod slid back so that it runs from s = -l2/4 to s = 3 l2/4). By the parallel-axis route,
1/2 m2 (l2/4)^2 w^2 + 1/2 (m2 l2^2/12) w^2 = 7/96 m2 l2^2 w^2, with
w^2 = s2^2 thetadot1^2 + thetadot2^2.

These are typed answers, what a student would enter; the expected answer itself is computed
by the library (exercises/ch05-link2.toml), and the tests check that these match it or not.
"""

#: The exercise.
K2_EXERCISE = "counterbalanced-link2-kinetic-energy"
#: Its right answer.
RIGHT_K2 = "7*m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/96"
#: A known mistake: the turning about the centre alone, 1/2 I_c w^2 (4/7 of the right one).
CENTRE_ONLY_K2 = "m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/24"
#: A known mistake: the chapter's K2 copied (the rod that starts at joint 2, 16/7 of it).
CHAPTER_K2 = "m2*l2^2*(thetadot1^2*s2^2 + thetadot2^2)/6"
