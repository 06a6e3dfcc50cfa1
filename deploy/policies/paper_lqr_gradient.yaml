# written by: curvetrack-offline train --config deploy/training/paper_lqr_gradient.yaml
basis: paper9
basis_params: []
weights: [-0.00010279752648812915, -0.00045661169262042265, 7.2007016042748432e-05, 8.4428693999147767e-06, 3.1335462660252256e-05, 1.9998824349271314, 1.0020627562979536, 0.3287183991853691, 6.2450314953700508]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 2
converged: true
residual: 1.1204658654741122
