# Thesis chapter 1, section 1.6: the 3-DOF Jaco study, with and without the sliding algorithm.
#
# What the text fixes (1.6): 13 subjects aged 21 to 30; a task done "both with and without the
# use of the algorithm", without it "the robot velocity was set to zero when a limitation was
# reached" (mode stop); "Subjects were not told which algorithm was used" (neutral labels, mode
# hidden); "the order was varied between subjects"; the task of Fig. 1.5, bringing the end
# effector to the way points while avoiding the objects, time and collisions recorded (1.6.1,
# 1.6.2); a second experiment with a secondary task dividing attention (1.6.3): a colour named
# every two seconds, the ink differing from the colour word spelled ("the word blue is spelled
# on the screen using a red font. The correct answer is then red"), an omission counting two
# mistakes, a wrong colour one, a collision three.
# What is guessed: "varied between subjects" is read as counterbalanced (a 2-condition Latin
# square, AB then BA); one recorded trial per condition; the Stroop colours beyond red and blue;
# the wording of the instructions. The text mentions no practice and no questionnaire in this
# chapter (participants' opinions were gathered informally, 1.6.4), so there are none here.
# The sliding condition is tr-tr: for a 3-D task both variants are chapter 1's single filter.
name: ch1-study
description: >
  Thesis 1.6: the 3-DOF Jaco's way-point task with the sliding algorithm and with the
  stop-at-limitation behaviour of a commercial robot, first with full attention (1.6.2), then
  with a Stroop colour-naming task dividing attention (1.6.3).
participants: 13
instructions: >
  You will steer a robot arm with the joystick. In each test, bring the tip of the arm through
  the way points in the order shown, as quickly as you can, without touching the objects in
  the workspace. The arm behaves differently from one test to the next; you will not be told
  how.
parts:
  # 1.6.2, first experiment: full attention
  - name: full-attention
    instructions: >
      Bring the tip of the arm through the four way points in order, as quickly as you can,
      without touching the objects or the thin posts.
    task:
      scene: ch1-waypoints
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stop, mode: stop}
    order: {kind: latin_square}
    trials: 1
    reveal_mode: false
  # 1.6.3, second experiment: divided attention
  - name: divided-attention
    instructions: >
      Do the same task again. Meanwhile a colour word appears on the screen every two seconds,
      written in another colour: say aloud the colour of the letters, not the word. A colour
      you do not name counts as two mistakes, a wrong colour as one, touching an object as
      three.
    task:
      scene: ch1-waypoints
    conditions:
      - {name: sliding, mode: tr-tr}
      - {name: stop, mode: stop}
    order: {kind: latin_square}
    trials: 1
    reveal_mode: false
    secondary_task:
      kind: stroop
      interval_s: 2.0
      colours: [red, green, blue, yellow]
      penalties: {omission: 2, wrong_colour: 1, collision: 3}
