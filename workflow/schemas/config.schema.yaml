$schema: "https://json-schema.org/draft/2020-12/schema"
description: springflow workflow configuration
type: object
additionalProperties: false
required: [networks, relaxation, shapes]
properties:
  lammps:
    type: object
    additionalProperties: false
    properties:
      executable:
        type: [string, "null"]
        description: LAMMPS binary; null uses the lmp of the installed lammps wheel
        default: null
      nprocs:
        type: integer
        minimum: 1
        default: 1
  networks:
    type: object
    description: named networks; a name is referenced by products and scenes
    minProperties: 1
    propertyNames:
      pattern: "^[A-Za-z0-9_.-]+$"
    additionalProperties:
      type: object
      required: [kind]
      properties:
        kind: {enum: [regular, amorphous]}
      allOf:
        - if: {properties: {kind: {const: regular}}}
          then:
            required: [p, q]
            additionalProperties: false
            properties:
              kind: {const: regular}
              p: {type: integer, minimum: 1, description: Caspar-Klug index p >= 1}
              q: {type: integer, minimum: 0, description: Caspar-Klug index q >= 0}
        - if: {properties: {kind: {const: amorphous}}}
          then:
            required: [n, seed]
            additionalProperties: false
            properties:
              kind: {const: amorphous}
              n: {type: integer, minimum: 4, description: number of particles}
              seed: {type: integer, minimum: 0}
  relaxation:
    type: object
    additionalProperties: false
    properties:
      dl_c:
        type: number
        exclusiveMinimum: 0
        maximum: 0.1
        default: 1.0e-10
        description: target max|l - l0| in l0 (the paper uses 1e-5, 1e-7, 1e-10)
      minimizer: {enum: [sd, cg, fire, quickmin, hftn], default: cg}
      polish: {enum: [sd, cg, fire, quickmin, hftn, null], default: fire}
      maxiter: {type: integer, minimum: 1, default: 100000}
      starts: {type: integer, minimum: 0, default: 0}
      compressions:
        type: array
        minItems: 1
        items: {type: number, exclusiveMinimum: 0, maximum: 1.5}
        default: [0.95, 0.9, 0.85]
      jitter: {type: number, minimum: 0, default: 0.05}
      anneal_steps: {type: integer, minimum: 0, default: 0}
      anneal_T: {type: number, exclusiveMinimum: 0, default: 1.0e-2}
      seed: {type: integer, minimum: 1, maximum: 899999999, default: 1}
      restart_above:
        type: number
        exclusiveMinimum: 0
        default: 1.0e-9
        description: extra starts run only while the best max|l - l0| exceeds this (l0)
      accept_unconverged:
        type: boolean
        default: false
        description: >-
          true: a network that misses dl_c is reported with what it reached;
          false: the minimization job fails with the value reached
  shapes:
    type: object
    additionalProperties: false
    required: [networks]
    properties:
      networks:
        type: array
        minItems: 1
        uniqueItems: true
        items: {type: string}
  stress_free_study:
    type: object
    additionalProperties: false
    properties:
      sizes:
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 4}
      seeds:
        type: array
        uniqueItems: true
        items: {type: integer, minimum: 0}
