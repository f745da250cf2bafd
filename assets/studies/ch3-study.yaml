# Thesis chapter 3, section 3.3: the UR5 study, the sliding algorithm's TR-TR and T-T/R-R
# variants against the virtual spring-damper (V.S.D.), then TR-TR against stop when colliding.
#
# What the text fixes (3.3, 3.3.1): 13 participants; two series of tests in the environment of
# Fig. 3.7. The full-task tests: TR-TR, T-T/R-R and V.S.D., "The order in which the algorithms
# were tested was randomized, and participants were given time to practice with the controller
# before they began"; the task is to navigate the end effector to each of the three zones "in
# the specific order indicated". After each of the three algorithms, a questionnaire based on
# the QUEAD [31]: "5 questions (1, 3, 9, 11, 13)" (3.3.4) on a "seven-point Likert scale (scores
# from 1 to 7, higher is better)" (Table 3.3), concerning "their level of comfort and
# confidence", "the user's comfort level while using each algorithm, the perceived efficiency
# while completing the task, the ease with which the participants could predict the motion of
# the robot and their overall appreciation of the help the algorithm provided" (3.3.1). The
# partial-task tests: TR-TR and stop when colliding, "simply reaching the first zone". The
# completion time is the objective measure.
#
# What is guessed:
# - the item wording: the thesis gives the QUEAD numbers and these themes, not the statements
#   (nor which number is which theme); the texts below are written from the themes, in the
#   order the thesis lists them, and are not the QUEAD's own wording;
# - the anchors' wording ("higher is better" fixes only their direction);
# - the practice: its length is not given, nor whether it came before each algorithm or once
#   before the series ("before they began"); 2 minutes before each condition here;
# - the partial task's order and practice (not stated; random as the full task's, same
#   practice) and that it had no questionnaire (3.3.4 reports it for the full task only);
# - one recorded trial per condition, the seeds, the instructions' wording;
# - that participants were not told the algorithm (chapter 1 says so; chapter 3 is silent).
# The V.S.D. keeps the filter's default mass, stiffness and damping: the thesis gives none.
name: ch3-study
description: >
  Thesis 3.3: the UR5's three-zone task with the sliding algorithm's TR-TR and T-T/R-R
  variants and the virtual spring-damper, each followed by five QUEAD items; then the first
  zone only with TR-TR and stop when colliding.
participants: 13
instructions: >
  You will steer a simulated robot arm with the joystick, in translation and in rotation. In
  each test, bring the tool into the target zones in the order shown, as quickly as you can.
  The arm's way of avoiding obstacles changes from one test to the next. Before each test you
  may practise; after some tests you will rate a few statements about the arm.
questionnaire:
  scale_points: 7
  anchors: [strongly disagree, strongly agree]
  items:
    - {id: quead_01, text: "I felt comfortable controlling the robot in this test."}
    - {id: quead_03, text: "I felt confident controlling the robot in this test."}
    - {id: quead_09, text: "I could complete the task efficiently in this test."}
    - {id: quead_11, text: "I could easily predict how the robot would move."}
    - {id: quead_13, text: "Overall, I appreciated the help the robot gave me to complete the task."}
parts:
  # 3.3.1 and 3.3.3: the full-task tests
  - name: full-task
    instructions: >
      Bring the tool into the three zones, one after the other, in the order shown.
    task:
      scene: ch3-zones
    conditions:
      - {name: tr-tr, mode: tr-tr}
      - {name: tt-rr, mode: tt-rr}
      - {name: vsd, mode: vsd}
    order: {kind: random, seed: 20180925}
    practice: {duration_s: 120}
    trials: 1
    reveal_mode: false
    questionnaire: true
  # 3.3.1 and 3.3.5: the partial-task tests, the first zone of the same environment
  - name: partial-task
    instructions: >
      Bring the tool into the first zone only.
    task:
      scene: ch3-zones
      targets: [zone_1]
    conditions:
      - {name: tr-tr, mode: tr-tr}
      - {name: stop, mode: stop}
    order: {kind: random, seed: 20180926}
    practice: {duration_s: 120}
    trials: 1
    reveal_mode: false
    questionnaire: false
