function frf_plot(file, term, png)
% FRF_PLOT  Magnitude and phase of one term of an frf container (from the `frf` tool):
% the receptance (or mobility, accelerance) at the response point for a unit harmonic force.
%
%   frf_plot('w.frf.mat')                   % the zz term (axial response to an axial force)
%   frf_plot('w.frf.mat', 'rr', 'rr.png')   % radial/radial, written to a PNG
%
% Terms: response direction then force direction, r radial, t tangential, z axial.
% Prints freq_hz and, for the term, magnitude, phase [deg], real and imaginary parts, as
% the `<term>_mag <term>_phase_deg <term>_re <term>_im` columns of `frf --tsv`.
if nargin < 2 || isempty(term), term = 'zz'; end
c = load(file);
if ~isfield(c, 'kind') || ~strcmp(c.kind, 'frf')
  error('frf_plot: %s is not an frf container', file);
end
terms = strsplit(strtrim(c.terms), ' ');
j = find(strcmp(terms, term));
if isempty(j)
  error('frf_plot: no term ''%s'' in %s (it has: %s)', term, file, c.terms);
end
f = c.freq_hz(:);
H = c.H_re(:, j) + 1i * c.H_im(:, j);
mag = abs(H);
phase = atan2(imag(H), real(H)) * 180 / pi;
units = struct('receptance', 'm/N', 'mobility', 'm/s/N', 'accelerance', 'm/s^2/N');
fprintf(1, '# %s %s [%s] at %g km/h, %s\n', c.quantity, term, units.(c.quantity), c.speed_kmh, c.damping);
fprintf(1, 'freq_hz\t%s_mag\t%s_phase_deg\t%s_re\t%s_im\n', term, term, term, term);
for k = 1:numel(f)
  fprintf(1, '%.17g\t%.17g\t%.17g\t%.17g\t%.17g\n', f(k), mag(k), phase(k), real(H(k)), imag(H(k)));
end

to_file = nargin > 2 && ~isempty(png);
if to_file
  fig = figure('visible', 'off');
else
  fig = figure();
end
subplot(2, 1, 1);
semilogy(f, mag, 'b-');
grid on;
xlim([f(1) f(end)]);
ylabel(sprintf('|H_{%s}| [%s]', term, units.(c.quantity)));
title(sprintf('%s %s, %g km/h', c.quantity, term, c.speed_kmh));
if isfield(c, 'poles_hz') && ~isempty(c.poles_hz)
  % the resonances in the band, as vertical lines
  yl = ylim();
  hold on;
  for p = c.poles_hz(:)'
    if p >= f(1) && p <= f(end), plot([p p], yl, 'k:'); end
  end
  hold off;
end
subplot(2, 1, 2);
plot(f, phase, 'r-');
xlim([f(1) f(end)]);
grid on;
xlabel('frequency [Hz]');
ylabel('phase [deg]');
if to_file
  set(fig, 'paperunits', 'inches', 'paperposition', [0 0 10 7]);  % 10 x 7 in: 720 x 504 px through gnuplot
  print(fig, png_device(), '-r100', png);
  close(fig);
end
end

function d = png_device()
% Octave without a display plots through gnuplot, whose own PNG terminal needs no
% Ghostscript; MATLAB and Octave's Qt toolkit print PNG themselves.
d = '-dpng';
if exist('OCTAVE_VERSION', 'builtin') && strcmp(graphics_toolkit(), 'gnuplot')
  d = '-dpngcairo';
end
end
