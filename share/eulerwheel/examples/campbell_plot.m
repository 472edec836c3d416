function campbell_plot(file, png)
% CAMPBELL_PLOT  The Campbell diagram of a campbell container (from the `campbell` tool):
% frequency of every root against speed, backward waves blue, forward red, standing
% (h = 0 and rigid) black. Prints the points plotted (speed, h, direction, frequency).
%
%   campbell_plot('w.campbell.mat')              % on screen
%   campbell_plot('w.campbell.mat', 'fig.png')   % written to a PNG (no window needed)
c = load(file);
if ~isfield(c, 'kind') || ~strcmp(c.kind, 'campbell')
  error('campbell_plot: %s is not a campbell container', file);
end
speed = c.speed_kmh(:);
% Roots are stored flat; root_speed is the 1-based index of the root's speed.
kmh = speed(double(c.root_speed(:)));
h = double(c.root_h(:));
dir = double(c.root_direction(:));          % -1 backward, 0 standing, +1 forward
f = abs(c.root_omega(:)) / (2 * pi);        % root_omega [rad/s] in the fixed frame

dirname = {'backward', 'standing', 'forward'};
fprintf(1, 'speed_kmh\th\tdirection\tfreq_hz\n');
for k = 1:numel(f)
  fprintf(1, '%.9g\t%d\t%s\t%.6f\n', kmh(k), h(k), dirname{dir(k) + 2}, f(k));
end

to_file = nargin > 1 && ~isempty(png);
if to_file
  fig = figure('visible', 'off');
else
  fig = figure();
end
hold on;
colours = {'b', 'k', 'r'};
for d = -1:1
  sel = dir == d;
  if any(sel)
    plot(kmh(sel), f(sel), [colours{d + 2} '.'], 'markersize', 10, 'displayname', dirname{d + 2});
  end
end
hold off;
grid on;
xlabel('speed [km/h]');
ylabel('frequency [Hz]');
title(sprintf('Campbell diagram (%s frame)', c.frame));
legend('location', 'northwest');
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
