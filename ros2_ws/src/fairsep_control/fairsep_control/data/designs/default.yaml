# The flight stack's default design (docs/synthesis.md): what the controller node and `make run`
# synthesise when no gains file is given, `synthesize --design default`, and a campaign's
# `case: design: default`. Its content is the envelope-robust design (one home for its numbers).
name: default
description: >-
  The envelope-robust switched design with integral action, certified over the envelope-3000
  airframe envelope (which contains the example campaign's).
same_as: envelope-robust
