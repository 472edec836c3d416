function modes_table(file)
% MODES_TABLE  The table of a modes container (from the `modes` tool): one line per mode,
% frequency [Hz], nodal diameters h, nodal circles nc, family, multiplicity.
%
%   modes_table('w.modes.mat')      % Octave or MATLAB; the file is a plain MAT v5 file
%
% The columns are those of `modes --tsv` (the same numbers, the same rounding).
c = load(file);
if ~isfield(c, 'kind') || ~strcmp(c.kind, 'modes')
  error('modes_table: %s is not a modes container', file);
end
% Integer variables are stored as int64: make them doubles before any arithmetic.
f = c.freq_hz(:); h = double(c.h(:)); nc = double(c.nc(:)); fam = double(c.family(:));
mult = double(c.multiplicity(:));
% family codes are 0-based indices into the comma-separated family_names
names = strsplit(c.family_names, ',');
fprintf(1, 'mode\tfreq_hz\th\tnc\tfamily\tmultiplicity\n');
for i = 1:numel(f)
  fprintf(1, '%d\t%.6f\t%d\t%d\t%s\t%d\n', i, f(i), h(i), nc(i), names{fam(i) + 1}, mult(i));
end
end
