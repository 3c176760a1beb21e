# MIL-F-8785C's longitudinal criteria and the dimensional-derivative form as a user meets them:
# the report's section, the JSON keys, the sweep columns, and every refusal with its exit code.
phugoid_cli_test(fq.TableSection 0 "longitudinal level: 2"
                 analyze configs/boeing-747-approach.yaml --format table)
phugoid_cli_test(fq.TableParagraphs 0 "3.2.1.3    flight-path stability"
                 analyze configs/boeing-747-approach.yaml --format table)
phugoid_cli_test(fq.CategoryGiven 0 "Flying qualities (MIL-F-8785C; category C, class III)"
                 analyze configs/boeing-747-approach.yaml --set flying_qualities.category=C --set flying_qualities.class=III --format table)
phugoid_cli_test(fq.JsonCapOfFc10 0 "\"cap_per_g_s2\": 0.1798649"
                 analyze configs/boeing-747-fc10-dimensional.yaml --format json)
phugoid_cli_test(fq.JsonCategorySource 0 "\"category_source\": \"default\""
                 analyze configs/boeing-747-fc10-dimensional.yaml --format json)
phugoid_cli_test(fq.JsonDimensionalModel 0 "\"axes\": \"body\""
                 analyze configs/boeing-747-fc10-dimensional.yaml --format json)
phugoid_cli_test(fq.CategoryAReason 0 "CAP 0.18 < 0.28 (Level 1 minimum)"
                 analyze configs/boeing-747-fc10-dimensional.yaml --set flying_qualities.category=A --format table)
phugoid_cli_test(fq.SweepCategories 0 "flying_qualities.category,fq_category,sp_level,fq_level\nA,A,2,2\nB,B,1,1\nC,C,1,1"
                 sweep configs/boeing-747-fc10-dimensional.yaml --vary flying_qualities.category=A,B,C
                 --columns flying_qualities.category,fq_category,sp_level,fq_level --format csv)
phugoid_cli_test(fq.SweepDerivative 0 "dimensional_derivatives.M_q,sp_damping_ratio"
                 sweep configs/boeing-747-fc10-dimensional.yaml --vary dimensional_derivatives.M_q=-0.6:-0.2:0.2
                 --columns dimensional_derivatives.M_q,sp_damping_ratio --format csv)
phugoid_cli_test(fq.ClassIIInCategoryC 2 "flying_qualities.class: class II in Category C: give II-L (land-based) or II-C"
                 analyze configs/boeing-747-approach.yaml --set flying_qualities.category=C --set flying_qualities.class=II)
phugoid_cli_test(fq.UnknownCategory 2 "expected a MIL-F-8785C Flight Phase Category (A, B, C), got \"D\""
                 analyze configs/boeing-747-approach.yaml --set flying_qualities.category=D)
phugoid_cli_test(fq.VaryIntoClassII 2 "class II in Category C"
                 sweep configs/boeing-747-approach.yaml --set flying_qualities.class=II --vary flying_qualities.category=B,C)
phugoid_cli_test(fq.DimensionalResponseNeedsItsModel 2
                 "dimensional_derivatives: the case is given by its dimensional derivatives: phugoid response and step take it with --model dimensional"
                 response configs/boeing-747-fc10-dimensional.yaml --set "perturbations=[{dV: 10 m/s}]")
phugoid_cli_test(fq.DimensionalStepHasNoThrust 2
                 "dimensional_derivatives: dimensional derivatives carry no thrust control (X_dT, Z_dT, M_dT): a step of --dthrust is not possible"
                 step configs/boeing-747-fc10-dimensional.yaml --model dimensional --dthrust 0.1)
phugoid_cli_test(fq.DimensionalSingular 2 "dimensional_derivatives.Z_wdot: Z_wdot = 1"
                 analyze configs/boeing-747-fc10-dimensional.yaml --set dimensional_derivatives.Z_wdot=1)
phugoid_cli_test(fq.DimensionalAlphaInStabilityAxes 2 "dimensional_derivatives.alpha0: must be 0 in stability axes"
                 analyze configs/boeing-747-fc10-dimensional.yaml --set dimensional_derivatives.axes=stability)
