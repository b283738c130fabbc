scenario: cologne8
seeds:
- 0
- 1
- 2
env_kwargs: {}
command: sb3-maddpg train --scenario cologne8 --seed S --out DIR  (S in 0, 1, 2)
delay_mean:
  0: 20.894921798631476
  1: 25.775659824046922
  2: 21.36709677419355
