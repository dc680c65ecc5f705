-- The second wall around lualatex (the first: every text a user gave is escaped).
--
-- Run by `lualatex --lua=<this file>` before the format and the document: Lua code that a
-- document could still reach (\directlua in a name that escaping failed to neutralise) can
-- write no file outside the compile's own folder, run no program, and reach no network.
-- LuaTeX's own --safer does most of this, but luaotfload (fontspec) refuses to run under it
-- ("luaotfload can't run with option --safer"), so the same list is closed here, with one
-- difference: files may be written inside the run's own folder, as luaotfload needs (it quits
-- without a writable cache: cgsolve puts this folder first in TEXMFCACHE, the usual caches
-- after it, where luaotfload still reads).

local function refused(name)
  return function()
    return nil, name .. " is disabled in cgsolve's TeX runs"
  end
end

-- the run's own folder: TeX starts in it (cgsolve's private temporary folder)
local work = lfs.currentdir()

-- a path inside the run's folder: relative, or absolute under it; never through ".."
local function inside(path)
  if type(path) ~= "string" or path == "" then return false end
  if path:sub(1, #work + 1) == work .. "/" then
    path = path:sub(#work + 2)
  end
  local first = path:sub(1, 1)
  if first == "/" or first == "\\" or first == "~" or path:find(":", 1, true) then
    return false
  end
  for part in path:gmatch("[^/\\]+") do
    if part == ".." then return false end
  end
  return true
end

local open = io.open
io.open = function(path, mode)
  mode = mode or "r"
  if mode:find("[wa+]") and not inside(path) then
    return nil, tostring(path) .. ": writing outside the TeX run's folder is disabled"
  end
  return open(path, mode)
end

local output = io.output
io.output = function(file)
  if type(file) == "string" and not inside(file) then
    return nil, file .. ": writing outside the TeX run's folder is disabled"
  end
  return output(file)
end

-- removing, renaming and making folders: inside the run's folder only (luaotfload tests its
-- cache folder by writing and removing a file)
local function guarded(name, f)
  return function(a, b, ...)
    if not inside(a) or (name == "os.rename" and not inside(b)) then
      return nil, tostring(a) .. ": " .. name .. " outside the TeX run's folder is disabled"
    end
    return f(a, b, ...)
  end
end
os.remove, os.rename = guarded("os.remove", os.remove), guarded("os.rename", os.rename)
for _, name in ipairs({"mkdir", "rmdir", "touch"}) do
  if lfs[name] ~= nil then lfs[name] = guarded("lfs." .. name, lfs[name]) end
end

-- no programs, no temporary files elsewhere, no locks or links, no other current folder
for _, name in ipairs({"execute", "exec", "spawn", "setenv", "tmpname", "tmpdir", "kpsepopen"}) do
  if os[name] ~= nil then os[name] = refused("os." .. name) end
end
io.popen = refused("io.popen")
io.tmpfile = refused("io.tmpfile")
for _, name in ipairs({"chdir", "lock", "unlock", "lock_dir", "link", "setmode"}) do
  if lfs[name] ~= nil then lfs[name] = refused("lfs." .. name) end
end

-- TeX's own \openout obeys openout_any, unless a callback renames the file: a name such a
-- callback gives must be inside the run's folder too (ltluatex takes callback.register after
-- this file has run, so it takes this one)
local register = callback.register
local finders = {find_write_file = true, find_output_file = true}
callback.register = function(name, f, ...)
  if finders[name] and type(f) == "function" then
    local find = f
    f = function(...)
      local path = find(...)
      if path ~= nil and not inside(path) then return nil end
      return path
    end
  end
  return register(name, f, ...)
end

-- no way back to the originals (the debug library reads a closure's upvalues) and no C code
debug = nil
package.loaded.debug = nil
package.loadlib = nil
if package.searchers then           -- C libraries by package.cpath: refused, the list kept as long
  for k = 3, #package.searchers do
    package.searchers[k] = function(name) return "\n\tno C library in cgsolve's TeX runs (" .. name .. ")" end
  end
end
-- ffi: LuaTeX's own start-up empties it when shell escape is off (as cgsolve runs it), and
-- needs to find it there to do so
