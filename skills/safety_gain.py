"""The static safety gain k_s of slipping avoidance: f_n = k_s f_nLS + |C_d ω̂| (3.49)–(3.50).

k_s ≥ 1 [-] scales the least force that keeps the grasp from slipping; pivoting's f_nP =
k_s f_t / μ (3.54) and velocity control's bias k_s f_nLS (3.61) take the same gain. FACTS: the
deployed controller ran k_s = 1.1. This is the one default: the contact model's controller
configs (skills.contact) and the `slipping_avoidance` stage's parameter (skills.catalog) take it;
a pipeline stage's `k_s` is the user's override. Kept out of skills.contact so that the catalog
reads it without importing the contact model.
"""

STATIC_SAFETY_GAIN = 1.1  # k_s [-]
