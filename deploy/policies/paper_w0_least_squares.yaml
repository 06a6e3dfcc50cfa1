# written by: curvetrack-offline train --config deploy/training/paper_w0_least_squares.yaml
# WARNING: training did not converge
basis: paper9
basis_params: []
weights: [-572.53975642709986, -175.0976143780816, -29.280558409893953, -0.3450352198195667, -0.1389483441017689, 0.15101332056706959, -4.0310468010399987, -5.75096507326724, -2404.2014960224983]
Q: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
R: [[1, 0], [0, 1]]
box: {v_min: 14, v_max: 24, w_max: 0.6}
v_d: 19
iteration: 30
converged: false
residual: 0.1258238303093448
