function matrices_check(file)
% MATRICES_CHECK  Sanity checks of a matrices container from `assemble` that a user can
% run before trusting a model: M symmetric, the gyroscopic matrix skew, the rigid-body
% motions in the null space of K, and the mass of the wheel two ways.
%
%   matrices_check('w.fe3d.mat')    % Model 1: assemble --model fe3d
%   matrices_check('w.axi.mat')     % Model 3: assemble (axisymmetric harmonics)
%   matrices_check('w.modal.mat')   % Model 2: assemble --model modal
%
% Each line is "name<TAB>value"; relative errors are max-norm ratios.
c = load(file);
if ~isfield(c, 'kind'), error('matrices_check: %s is not an eulerwheel container', file); end
switch c.kind
  case 'fe3d-matrices'
    check_fe3d(c);
  case 'axi-matrices'
    check_axi(c);
  case 'modal-matrices'
    check_modal(c);
  otherwise
    error('matrices_check: %s holds a %s, not fe3d/axi/modal matrices', file, c.kind);
end
end

function e = rel(A, B)
% |A| of a difference relative to |B|, max norms (sparse-friendly)
e = full(max(abs(A(:)))) / max(full(max(abs(B(:)))), realmin);
end

function say(name, value)
fprintf(1, '%s\t%.17g\n', name, value);
end

function Q = first_moment(nodes, elements)
% int r dA over a straight-sided (Q4) section, (z, r) nodes: the polygon formula per
% element. The volume of revolution is 2 pi Q (Pappus).
Q = 0;
for e = 1:size(elements, 1)
  v = double(elements(e, :));              % 1-based in the file, as MATLAB indexes
  z = nodes(v, 1); r = nodes(v, 2);
  zn = z([2:end 1]); rn = r([2:end 1]);
  Q = Q + abs(sum((z .* rn - zn .* r) .* (r + rn)) / 6);
end
end

function check_fe3d(c)
n = size(c.mesh_nodes, 1);
say('M_symmetry', rel(c.M - c.M', c.M));
say('K_symmetry', rel(c.K - c.K', c.K));
say('G_skewness', rel(c.G + c.G', c.G));
% The six rigid motions of the free wheel: translations, and rotations u = w x X.
X = c.mesh_nodes; R = zeros(3 * n, 6);
for d = 1:3
  R(d:3:end, d) = 1;
end
R(1:3:end, 4) = 0;        R(2:3:end, 4) = -X(:, 3); R(3:3:end, 4) = X(:, 2);   % about x
R(1:3:end, 5) = X(:, 3);  R(2:3:end, 5) = 0;        R(3:3:end, 5) = -X(:, 1);  % about y
R(1:3:end, 6) = -X(:, 2); R(2:3:end, 6) = X(:, 1);  R(3:3:end, 6) = 0;         % about z
kscale = full(max(sum(abs(c.K), 2)));
res = 0;
for k = 1:6
  res = max(res, max(abs(c.K * R(:, k))) / (kscale * max(abs(R(:, k)))));
end
say('K_rigid_residual', res);
% Mass: a rigid translation t has kinetic energy 1/2 m |t|^2, so t' M t = m for each of
% the three directions (the same number three ways).
m = [R(:, 1)' * c.M * R(:, 1), R(:, 2)' * c.M * R(:, 2), R(:, 3)' * c.M * R(:, 3)];
say('mass_from_M_kg', mean(m));
say('mass_xyz_spread', (max(m) - min(m)) / mean(m));
% Closed form of the straight-chord (H8) ring of N sectors: each sector's volume is
% sin(2 pi / N) int r dA over the section, so m = rho N sin(2 pi / N) Q.
if strcmp(c.mesh_element_type, 'H8') && strcmp(c.mesh_section_element_type, 'Q4')
  N = double(c.mesh_sectors);
  say('mass_closed_form_kg', c.rho * N * sin(2 * pi / N) * first_moment(c.mesh_section_nodes, c.mesh_section_elements));
end
end

function check_axi(c)
% Real form per harmonic: M, K_h, Gs_h are all symmetric (the physical gyroscopic block is
% i Gs_h, Hermitian-skew).
n = size(c.mesh_nodes, 1);
say('M_symmetry', rel(c.M - c.M', c.M));
z = c.mesh_nodes(:, 1); r = c.mesh_nodes(:, 2);
res0 = 0; res1 = 0;
for h = double(c.harmonics(:))'
  K = c.(sprintf('K_%d', h)); G = c.(sprintf('Gs_%d', h));
  say(sprintf('K_%d_symmetry', h), rel(K - K', K));
  say(sprintf('Gs_%d_symmetry', h), rel(G - G', G));
  kscale = full(max(sum(abs(K), 2)));
  V = zeros(3 * n, 2);
  if h == 0
    V(3:3:end, 1) = 1;     % axial translation (V_z = 1)
    V(2:3:end, 2) = r;     % spin about the axis (u_theta = r)
  elseif h == 1
    % lateral translation u_x = 1: u_r = cos, u_theta = -sin -> W = (1, i, 0), V = (1, 1, 0);
    % tilt about y, u = (z, 0, -x): W = (z, i z, -r), V = (z, z, -r)
    V(1:3:end, 1) = 1;  V(2:3:end, 1) = 1;
    V(1:3:end, 2) = z;  V(2:3:end, 2) = z;  V(3:3:end, 2) = -r;
  else
    continue;
  end
  for k = 1:2
    e = max(abs(K * V(:, k))) / (kscale * max(abs(V(:, k))));
    if h == 0, res0 = max(res0, e); else res1 = max(res1, e); end
  end
end
say('K_0_rigid_residual', res0);
if any(double(c.harmonics) == 1), say('K_1_rigid_residual', res1); end
% Mass: the axial translation t' M t (M is the mass of the whole ring: 2 pi is in it).
t = zeros(3 * n, 1); t(3:3:end) = 1;
say('mass_from_M_kg', t' * c.M * t);
if strcmp(c.mesh_element_type, 'Q4')
  say('mass_closed_form_kg', c.rho * 2 * pi * first_moment(c.mesh_nodes, c.mesh_elements));
end
end

function check_modal(c)
m = size(c.M, 1);
say('M_minus_identity', max(max(abs(c.M - eye(m)))));
say('G_skewness', rel(c.G + c.G', c.G));
say('K_offdiagonal', rel(c.K - diag(diag(c.K)), c.K));
f = sqrt(max(diag(c.K), 0)) / (2 * pi);
say('rigid_modes', sum(f < 1));
% Mass-normalised basis: trace(Phi' M Phi) = trace(I) = the number of basis modes.
say('trace_M', trace(c.M));
say('basis_modes', m);
end
